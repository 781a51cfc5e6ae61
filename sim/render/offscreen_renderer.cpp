#include "sim/render/offscreen_renderer.hpp"

#include <algorithm>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/render/emitter_footprint.hpp"
#include "sim/world/robot_mjcf.hpp"
#include "sim/world/world.hpp"

namespace sim {
namespace {
constexpr int kMaxGeoms = 1000;  // the scene has a few dozen; the rest is room for decoration
}  // namespace

OffscreenRenderer::OffscreenRenderer(const mjModel* model, const EglContext& context,
                                     const char* camera_name)
    : model_(model), context_(context) {
  const int camera_id = mj_name2id(model, mjOBJ_CAMERA, camera_name);
  if (camera_id < 0)
    throw std::invalid_argument(fmt::format("renderer: model has no camera '{}'", camera_name));
  width_ = model->vis.global.offwidth;
  height_ = model->vis.global.offheight;
  context_.makeCurrent();
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = camera_id;
  camera_id_ = camera_id;
  mjv_defaultScene(&scene_);
  mjv_makeScene(model, &scene_, kMaxGeoms);
  // Cheap, deterministic scene: no shadows, skybox, fog or haze. Reflections stay on: MuJoCo
  // draws them only for planes whose material has reflectance > 0 (a glossy floor, which then
  // mirrors the light bars in the emitter pass too); with reflectance 0 they cost nothing.
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_REFLECTION] = 1;
  scene_.flags[mjRND_SKYBOX] = 0;
  scene_.flags[mjRND_FOG] = 0;
  scene_.flags[mjRND_HAZE] = 0;
  mjr_defaultContext(&gl_);
  mjr_makeContext(model, &gl_, mjFONTSCALE_50);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  if (gl_.currentBuffer != mjFB_OFFSCREEN || gl_.offWidth != width_ || gl_.offHeight != height_) {
    mjr_freeContext(&gl_);
    mjv_freeScene(&scene_);
    throw std::runtime_error(
        fmt::format("renderer: offscreen framebuffer {}x{} unavailable (got {}x{})", width_,
                    height_, gl_.offWidth, gl_.offHeight));
  }
  rgb_.resize(static_cast<size_t>(width_) * height_ * 3);
  is_emitter_.assign(static_cast<size_t>(model->nmat), 0);
  for (int m = 0; m < model->nmat; ++m) {
    const char* name = model->names + model->name_matadr[m];
    if (std::strncmp(name, mjcf::kEmitterPrefix, std::strlen(mjcf::kEmitterPrefix)) == 0) {
      is_emitter_[static_cast<size_t>(m)] = 1;
      emitter_materials_.push_back(m);
    }
  }
}

OffscreenRenderer::OffscreenRenderer(const World& world, const EglContext& context)
    : OffscreenRenderer(world.model(), context) {}

OffscreenRenderer::~OffscreenRenderer() {
  try {
    context_.makeCurrent();
  } catch (...) {
    // The GL objects die with the context anyway; never throw from a destructor.
  }
  mjr_freeContext(&gl_);
  mjv_freeScene(&scene_);
}

void OffscreenRenderer::render(mjData* data, cv::Mat& out) {
  draw(data, camera_, {width_, height_}, nullptr, out);
}

void OffscreenRenderer::renderView(mjData* data, const mjvCamera& camera, cv::Size size,
                                   const SceneHook& hook, cv::Mat& out) {
  if (size.width < 1 || size.height < 1 || size.width > width_ || size.height > height_) {
    throw std::invalid_argument(
        fmt::format("renderer: view {}x{} does not fit the {}x{} offscreen buffer", size.width,
                    size.height, width_, height_));
  }
  mjvCamera view = camera;  // mjv_updateScene takes it non-const (it may clamp a free camera)
  draw(data, view, size, hook ? &hook : nullptr, out);
}

void OffscreenRenderer::draw(mjData* data, mjvCamera& camera, cv::Size size, const SceneHook* hook,
                             cv::Mat& out) {
  context_.makeCurrent();
  mjv_updateScene(model_, data, &option_, nullptr, &camera, mjCAT_ALL, &scene_);
  if (hook) (*hook)(scene_);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  const mjrRect viewport{0, 0, size.width, size.height};
  mjr_render(viewport, &scene_, &gl_);
  out.create(size.height, size.width, CV_8UC3);
  readBack(size, out);
}

// The bottom-left `size` of the framebuffer into `out` (that size, possibly a sub-matrix).
void OffscreenRenderer::readBack(cv::Size size, cv::Mat out) {
  const mjrRect viewport{0, 0, size.width, size.height};
  mjr_readPixels(rgb_.data(), nullptr, viewport, &gl_);
  // OpenGL rows run bottom-up in RGB; OpenCV wants top-down BGR.
  const cv::Mat gl_rows(size.height, size.width, CV_8UC3, rgb_.data());
  cv::flip(gl_rows, out, 0);
  cv::cvtColor(out, out, cv::COLOR_RGB2BGR);
}

// Draws the current scene through the part of `full`'s frustum that images `region` (top row
// first) of the camera frame, into a viewport of the region's size: the same pixels as the
// whole-frame render there. mjr_render sets the frustum's width from the viewport's aspect
// ratio around frustum_center, so only the centre, bottom and top change.
void OffscreenRenderer::renderRegion(const mjvGLCamera& full, const cv::Rect& region,
                                     cv::Mat& out) {
  const float span = full.frustum_top - full.frustum_bottom;  // frame height at near
  const float per_px = span / static_cast<float>(height_);
  const float left = full.frustum_center - 0.5f * per_px * static_cast<float>(width_);
  for (mjvGLCamera& cam : scene_.camera) {  // both eyes: mono renders their average
    cam.frustum_center = left + per_px * (static_cast<float>(region.x) + 0.5f * region.width);
    cam.frustum_top = full.frustum_top - per_px * static_cast<float>(region.y);
    cam.frustum_bottom = full.frustum_top - per_px * static_cast<float>(region.y + region.height);
  }
  mjr_render({0, 0, region.width, region.height}, &scene_, &gl_);
  readBack(region.size(), out(region));
}

// Without lights MuJoCo's fixed-function fragment is rgba * (emission + A), A a constant
// ambient term of its GL state (0.3 with MuJoCo 2.2.2), so an emitter with emission 1 and
// rgba colour / (1 + A) shows exactly its colour, and rgba 0 is black (and still writes
// depth, so emitters stay occluded).
void OffscreenRenderer::recolourForEmitters(mjvScene& scene) const {
  scene.nlight = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    mjvGeom& g = scene.geoms[i];
    int mat = -1;
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0) mat = model_->geom_matid[g.objid];
    const bool emitter = mat >= 0 && is_emitter_[static_cast<size_t>(mat)];
    g.texid = -1;
    g.specular = 0.f;
    g.shininess = 0.f;
    if (emitter) {
      const float level =
          static_cast<float>(model_->mat_emission[mat] / OffscreenRenderer::kEmitterScale);
      for (int c = 0; c < 3; ++c)
        g.rgba[c] = std::min(1.f, model_->mat_rgba[4 * mat + c] * level) /
                    static_cast<float>(1.0 + unlit_ambient_);
      g.emission = 1.f;
      g.reflectance = 0.f;
    } else {
      g.rgba[0] = g.rgba[1] = g.rgba[2] = 0.f;
      g.emission = 0.f;  // reflectance kept: a glossy floor mirrors the emitters
    }
  }
}

// Tracers and other non-model emitters: unlit spheres in the same units as recoloured
// emitter geoms (colour x emission / kEmitterScale, A divided out). Skipped when the scene
// is full (it has room for hundreds).
void OffscreenRenderer::addEmitterSpheres(mjvScene& scene,
                                          const std::vector<EmitterSphere>& spheres) const {
  for (const EmitterSphere& s : spheres) {
    if (scene.ngeom >= scene.maxgeom) return;
    const mjtNum size[3] = {s.radius, s.radius, s.radius};
    const float level = static_cast<float>(s.emission / OffscreenRenderer::kEmitterScale);
    float rgba[4] = {0.f, 0.f, 0.f, 1.f};
    for (int c = 0; c < 3; ++c)
      rgba[c] = std::min(1.f, static_cast<float>(s.rgb[c]) * level) /
                static_cast<float>(1.0 + unlit_ambient_);
    mjvGeom* g = scene.geoms + scene.ngeom++;
    mjv_initGeom(g, mjGEOM_SPHERE, size, s.center.data(), nullptr, rgba);
    g->category = mjCAT_DECOR;
    g->emission = 1.f;
    g->specular = g->shininess = g->reflectance = 0.f;
  }
}

// A from one render with every geom white and unlit: what any covered pixel shows.
void OffscreenRenderer::measureUnlitAmbient(mjData* data) {
  const SceneHook white = [](mjvScene& scene) {
    scene.nlight = 0;
    for (int i = 0; i < scene.ngeom; ++i) {
      mjvGeom& g = scene.geoms[i];
      g.texid = -1;
      g.rgba[0] = g.rgba[1] = g.rgba[2] = 1.f;
      g.emission = g.specular = g.reflectance = 0.f;
    }
  };
  cv::Mat out;
  draw(data, camera_, {width_, height_}, &white, out);
  double max_value = 0.0;
  cv::minMaxLoc(out.reshape(1), nullptr, &max_value);
  unlit_ambient_ = max_value / 255.0;
  ambient_measured_ = true;
}

void OffscreenRenderer::renderEmitters(mjData* data, cv::Mat& out, bool whole_frame,
                                       const std::vector<EmitterSphere>& spheres) {
  if (!ambient_measured_) measureUnlitAmbient(data);
  std::optional<std::vector<cv::Rect>> regions;
  if (!whole_frame)
    regions = emitterFootprint(model_, data, camera_id_, {width_, height_}, is_emitter_, spheres);
  if (!regions) {
    const SceneHook hook = [this, &spheres](mjvScene& scene) {
      recolourForEmitters(scene);
      addEmitterSpheres(scene, spheres);
    };
    draw(data, camera_, {width_, height_}, &hook, out);
    return;
  }
  out.create(height_, width_, CV_8UC3);
  out.setTo(cv::Scalar::all(0));
  if (regions->empty()) return;
  context_.makeCurrent();
  mjv_updateScene(model_, data, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  recolourForEmitters(scene_);
  addEmitterSpheres(scene_, spheres);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  const mjvGLCamera full = mjv_averageCamera(&scene_.camera[0], &scene_.camera[1]);
  for (const cv::Rect& r : *regions) renderRegion(full, r, out);
}

cv::Mat OffscreenRenderer::render(mjData* data) {
  cv::Mat out;
  render(data, out);
  return out;
}

cv::Mat OffscreenRenderer::render(World& world) { return render(world.mutableData()); }

}  // namespace sim
