// Renders the gimbal camera's view into MuJoCo's offscreen framebuffer and reads it back
// as an OpenCV BGR image (top row first). One mjvScene / mjrContext, made once.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>

#include "sim/egl_context.hpp"

namespace sim {

class World;

class OffscreenRenderer {
 public:
  // Renders `camera_name` at the model's offscreen size (<visual><global offwidth/offheight>).
  // The context must outlive the renderer; it is made current here and in every render().
  OffscreenRenderer(const mjModel* model, const EglContext& context, const char* camera_name = "gimbal_cam");
  explicit OffscreenRenderer(const World& world, const EglContext& context);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // The current state of `data` (positions must be up to date, as World keeps them).
  // `out` is reused when it already has the right size and type (CV_8UC3).
  void render(mjData* data, cv::Mat& out);
  cv::Mat render(mjData* data);
  cv::Mat render(World& world);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  const mjModel* model_;
  const EglContext& context_;
  mjvScene scene_;
  mjrContext gl_;
  mjvOption option_;
  mjvCamera camera_;
  int width_ = 0, height_ = 0;
  std::vector<unsigned char> rgb_;  // bottom row first, as OpenGL reads it
};

}  // namespace sim
