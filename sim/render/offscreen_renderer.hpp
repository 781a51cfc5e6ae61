// Renders the gimbal camera's view into MuJoCo's offscreen framebuffer and reads it back
// as an OpenCV BGR image (top row first). One mjvScene / mjrContext, made once. The same
// scene and context also render any other mjvCamera (e.g. a free chase camera) into a
// smaller viewport, with a hook that adds decoration geoms after mjv_updateScene.
#pragma once

#include <functional>
#include <vector>

#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>

#include "sim/render/egl_context.hpp"

namespace sim {

class World;

class OffscreenRenderer {
 public:
  // Renders `camera_name` at the model's offscreen size (<visual><global offwidth/offheight>).
  // The context must outlive the renderer; it is made current here and in every render().
  OffscreenRenderer(const mjModel* model, const EglContext& context,
                    const char* camera_name = "gimbal_cam");
  explicit OffscreenRenderer(const World& world, const EglContext& context);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // The current state of `data` (positions must be up to date, as World keeps them).
  // `out` is reused when it already has the right size and type (CV_8UC3).
  void render(mjData* data, cv::Mat& out);
  cv::Mat render(mjData* data);
  cv::Mat render(World& world);

  // Called after mjv_updateScene and before mjr_render: may append geoms (scene.ngeom <
  // scene.maxgeom) or edit the ones there. Empty: render the model's geoms only.
  using SceneHook = std::function<void(mjvScene& scene)>;
  // Renders `camera` (any mjvCamera type; fixed cameras keep their own fovy, free ones use
  // the model's vis.global.fovy) into the bottom-left `size` of the offscreen buffer.
  // `size` must fit in width() x height(); the gimbal camera's render() is unaffected.
  void renderView(mjData* data, const mjvCamera& camera, cv::Size size, const SceneHook& hook,
                  cv::Mat& out);
  // Scene geometry capacity (the model's geoms use a few dozen of it).
  int maxGeoms() const { return scene_.maxgeom; }

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  const mjModel* model_;
  const EglContext& context_;
  mjvScene scene_;
  mjrContext gl_;
  mjvOption option_;
  mjvCamera camera_;
  void draw(mjData* data, mjvCamera& camera, cv::Size size, const SceneHook* hook, cv::Mat& out);

  int width_ = 0, height_ = 0;
  std::vector<unsigned char> rgb_;  // bottom row first, as OpenGL reads it
};

}  // namespace sim
