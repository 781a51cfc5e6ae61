// Rendering and camera-model cost per frame (wall-clock: llvmpipe renders on worker threads).
// Reference: a plain MuJoCo scene renders 1280x1024 in about 11 ms on the software device.
#include <random>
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

// The camera model alone on a rendered frame: exposure/gain, read noise, and optionally
// lens distortion (arg 2) and motion-blur sub-frames (arg 3).
void BM_CameraModel(benchmark::State& state) {
  sim::Scenario s = sceneAt(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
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

// One complete camera frame: render, distortion, noise (no blur).
void BM_FullFrame(benchmark::State& state) {
  sim::Scenario s = sceneAt(1280, 1024);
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

}  // namespace

BENCHMARK_MAIN();
