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
#include "sim/render/emitter_sphere.hpp"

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

  // The emitter pass: only the light of emissive geoms (material name "emit_*"), with the
  // other geoms black so that they still occlude. An emitter pixel is its material's rgba
  // times emission / kEmitterScale (so emission up to kEmitterScale stays below 255), with
  // MSAA edge coverage; everything else is 0 (or the floor's reflection of emitters when the
  // scene renders reflections). CV_8UC3 BGR like render(). Drawn only in the rectangles
  // where emitters and their reflections can project (sim/render/emitter_footprint.hpp).
  static constexpr double kEmitterScale = 2.0;
  // `whole_frame`: draw every pixel regardless (the reference the regions are tested against).
  // `spheres`: glowing spheres that are not model geoms (tracers), drawn as emitters too.
  void renderEmitters(mjData* data, cv::Mat& out, bool whole_frame = false,
                      const std::vector<EmitterSphere>& spheres = {});
  bool hasEmitters() const { return !emitter_materials_.empty(); }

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
  void renderRegion(const mjvGLCamera& full, const cv::Rect& region, cv::Mat& out);
  void readBack(cv::Size size, cv::Mat out);
  void recolourForEmitters(mjvScene& scene) const;
  void addEmitterSpheres(mjvScene& scene, const std::vector<EmitterSphere>& spheres) const;
  void measureUnlitAmbient(mjData* data);

  double unlit_ambient_ = 0.0;  // what an unlit white geom shows (A, see the .cpp)
  bool ambient_measured_ = false;

  std::vector<int> emitter_materials_;  // material ids named "emit_*"
  std::vector<char> is_emitter_;        // per material id
  int camera_id_ = -1;

  int width_ = 0, height_ = 0;
  std::vector<unsigned char> rgb_;  // bottom row first, as OpenGL reads it
};

}  // namespace sim
