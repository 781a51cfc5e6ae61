// Rendering and camera-model cost per frame (wall-clock: llvmpipe renders on worker threads).
// Reference: a plain MuJoCo scene renders 1280x1024 in about 11 ms on the software device.
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "sim/plant/projectile_field.hpp"
#include "sim/render/chase_view.hpp"
#include "sim/render/egl_context.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/sensors/camera_model.hpp"
#include "sim/world/world.hpp"

namespace {

sim::Scenario sceneAt(int width, int height) {
  sim::Scenario s;
  s.camera.width = width;
  s.camera.height = height;
  s.enemy.position = {3.0, 0.1};
  return s;
}

const sim::EglContext& context() {
  static const sim::EglContext ctx;
  return ctx;
}

// Render + readback + flip to BGR, one physics step between frames.
void BM_RenderReadback(benchmark::State& state) {
  const sim::Scenario s =
      sceneAt(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  sim::World world(s);
  sim::OffscreenRenderer renderer(world, context());
  cv::Mat frame;
  for (auto _ : state) {
    world.step();
    renderer.render(world.mutableData(), frame);
    benchmark::DoNotOptimize(frame.data);
  }
  state.SetLabel(context().glRenderer());
}
BENCHMARK(BM_RenderReadback)
    ->Args({640, 512})
    ->Args({1280, 1024})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The video's chase camera at the camera's size: free camera framing both robots, plus the
// tracer geoms of a few projectiles in flight (relaunched as they land), render + readback.
void BM_ChaseView(benchmark::State& state) {
  const sim::Scenario s =
      sceneAt(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  sim::World world(s);
  sim::OffscreenRenderer renderer(world, context());
  const sim::ChaseView chase(world, sim::ChaseView::fitting({renderer.width(), renderer.height()}));
  sim::ProjectileField field(world, s.shooter.drag_k);
  cv::Mat frame;
  int step = 0;
  for (auto _ : state) {
    if (step++ % 20 == 0 && field.inFlight() < 5) {
      const sim::Pose muzzle = world.muzzlePose();
      field.launch(world.time(), muzzle.position, 23.0 * muzzle.R.col(0));
    }
    field.step(world.time(), world.timestep(), world.armorPlates());
    world.step();
    chase.render(world, field, renderer, frame);
    benchmark::DoNotOptimize(frame.data);
  }
  state.SetLabel(context().glRenderer());
}
BENCHMARK(BM_ChaseView)
    ->Args({640, 512})
    ->Args({1280, 1024})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The simple camera model alone on a rendered frame: exposure/gain, read noise, and optionally
// lens distortion (arg 2) and motion-blur sub-frames (arg 3).
void BM_CameraModel(benchmark::State& state) {
  sim::Scenario s = sceneAt(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  s.camera.model = sim::CameraSpec::Model::Simple;  // today's model; realistic: below
  if (state.range(2)) s.camera.distortion = {-0.15, 0.06, 0.001, -0.0005, 0.0};
  s.camera.blur_subframes = static_cast<int>(state.range(3));
  sim::World world(s);
  sim::OffscreenRenderer renderer(world, context());
  const sim::CameraModel camera(s.camera);
  const std::vector<cv::Mat> subframes(static_cast<size_t>(s.camera.blur_subframes),
                                       renderer.render(world));
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    cv::Mat out = camera.expose(subframes, rng);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_CameraModel)
    ->ArgNames({"w", "h", "distort", "subframes"})
    ->Args({640, 512, 0, 1})
    ->Args({1280, 1024, 0, 1})
    ->Args({1280, 1024, 1, 1})
    ->Args({1280, 1024, 1, 3})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One complete camera frame (simple model): render, distortion, noise (no blur).
void BM_FullFrame(benchmark::State& state) {
  sim::Scenario s = sceneAt(1280, 1024);
  s.camera.model = sim::CameraSpec::Model::Simple;
  s.camera.distortion = {-0.15, 0.06, 0.001, -0.0005, 0.0};
  sim::World world(s);
  sim::OffscreenRenderer renderer(world, context());
  const sim::CameraModel camera(s.camera);
  std::mt19937_64 rng(1);
  cv::Mat frame;
  for (auto _ : state) {
    world.step();
    renderer.render(world.mutableData(), frame);
    cv::Mat out = camera.expose(frame, rng);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_FullFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// The realistic camera (camera.model: realistic), on one lit render and the emitter pass
// rendered `emitter_subframes` (3) times of a plate 3 m away.
struct RealisticInputs {
  sim::Scenario s = sceneAt(1280, 1024);
  std::vector<sim::TimedRender> lit, emitters;
  std::vector<cv::Mat> lit_mats, emitter_mats;
};

const RealisticInputs& realisticInputs() {
  static const RealisticInputs in = [] {
    RealisticInputs r;
    sim::World world(r.s);
    sim::OffscreenRenderer renderer(world, context());
    const sim::PhysicalCamera cam(r.s.camera);
    r.lit_mats.push_back(renderer.render(world));
    r.lit.push_back({r.lit_mats[0], 0.0});
    for (double t : cam.subframeOffsets(r.s.camera.sensor.emitter_subframes)) {
      cv::Mat e;
      renderer.renderEmitters(world.mutableData(), e);
      r.emitter_mats.push_back(e);
      r.emitters.push_back({e, t});
    }
    return r;
  }();
  return in;
}

// The emitter pass: render with recoloured geoms + readback, in the rectangles around the
// emitters (whole_frame:0, what the camera pipeline does) or over the whole frame (1).
void BM_EmitterPassRender(benchmark::State& state) {
  const sim::Scenario s = sceneAt(1280, 1024);
  sim::World world(s);
  sim::OffscreenRenderer renderer(world, context());
  cv::Mat frame;
  for (auto _ : state) {
    world.step();
    renderer.renderEmitters(world.mutableData(), frame, state.range(0) != 0);
    benchmark::DoNotOptimize(frame.data);
  }
  state.SetLabel(context().glRenderer());
}
BENCHMARK(BM_EmitterPassRender)
    ->ArgName("whole_frame")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One stage of the realistic chain at 1280x1024: 0 lit mosaic (sensorIrradiance without
// emitters), 1 emitter regions, 2 emitter irradiance (crosstalk + PSF, all regions),
// 3 digitise (vignetting, exposure, noise, ADC), 4 demosaic, 5 the whole expose().
void BM_RealisticStage(benchmark::State& state) {
  const RealisticInputs& in = realisticInputs();
  const sim::PhysicalCamera cam(in.s.camera);
  const cv::Mat irradiance = cam.sensorIrradiance(in.lit, in.emitters);
  std::mt19937_64 rng(1);
  const cv::Mat raw = cam.digitise(irradiance, rng);
  const cv::Mat weights = cam.rowWeights(in.emitters);
  const std::vector<cv::Rect> regions = cam.emitterRegions(in.emitters);
  for (auto _ : state) {
    switch (state.range(0)) {
      case 0:
        benchmark::DoNotOptimize(cam.sensorIrradiance(in.lit, {}).data);
        break;
      case 1:
        benchmark::DoNotOptimize(cam.emitterRegions(in.emitters).size());
        break;
      case 2:
        for (const cv::Rect& r : regions)
          benchmark::DoNotOptimize(cam.emitterIrradiance(in.emitters, weights, r).data);
        break;
      case 3:
        benchmark::DoNotOptimize(cam.digitise(irradiance, rng).data);
        break;
      case 4:
        benchmark::DoNotOptimize(sim::PhysicalCamera::demosaic(raw).data);
        break;
      default:
        benchmark::DoNotOptimize(cam.expose(in.lit, in.emitters, rng).data);
        break;
    }
  }
  state.SetLabel(std::to_string(regions.size()) + " emitter regions");
}
BENCHMARK(BM_RealisticStage)
    ->ArgName("stage")
    ->DenseRange(0, 5)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One complete realistic camera frame: lit render, 3 emitter renders, the whole chain.
void BM_FullFrameRealistic(benchmark::State& state) {
  const sim::Scenario s = sceneAt(1280, 1024);
  sim::World world(s);
  sim::OffscreenRenderer renderer(world, context());
  const sim::CameraModel camera(s.camera);
  std::mt19937_64 rng(1);
  std::vector<cv::Mat> lit(1), emitters(static_cast<size_t>(s.camera.sensor.emitter_subframes));
  for (auto _ : state) {
    world.step();
    renderer.render(world.mutableData(), lit[0]);
    for (cv::Mat& e : emitters) renderer.renderEmitters(world.mutableData(), e);
    cv::Mat out = camera.expose(lit, emitters, rng);
    benchmark::DoNotOptimize(out.data);
  }
  state.SetLabel(context().glRenderer());
}
BENCHMARK(BM_FullFrameRealistic)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
