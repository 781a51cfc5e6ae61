// Determinism: one scenario and seed give byte-identical camera frames, noise included.
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "sim/render/egl_context.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/sensors/camera_model.hpp"
#include "sim/world/world.hpp"

namespace sim {
namespace {

constexpr uint64_t kCameraNoiseStream = 0x63616d657261ull;  // "camera"

Scenario busyScenario(uint64_t seed) {
  Scenario s;
  s.seed = seed;
  s.camera.width = 640;
  s.camera.height = 512;
  s.camera.model = CameraSpec::Model::Simple;  // the realistic one: physical_camera_test.cpp
  s.camera.blur_subframes = 3;
  s.camera.read_noise = 2.0;
  s.camera.distortion = {-0.12, 0.04, 0.001, 0.0005, 0.0};
  s.enemy.spin = {SpinProfile::Kind::Random, 0.0};
  s.enemy.spin.min_rate = 3.0;
  s.enemy.spin.max_rate = 9.0;
  s.enemy.position = {3.0, 0.2};
  s.enemy.translation.kind = TranslationProfile::Kind::Strafe;
  s.enemy.translation.amplitude = 0.3;
  s.gimbal.sweep_yaw_amplitude = 0.05;
  return s;
}

// Frames of a short run: each frame's sub-frames are rendered at consecutive physics steps.
std::vector<cv::Mat> runFrames(const Scenario& s, const EglContext& context, int frames) {
  World world(s);
  OffscreenRenderer renderer(world, context);
  const CameraModel camera(s.camera);
  std::mt19937_64 noise(deriveSeed(s.seed, kCameraNoiseStream));
  std::vector<cv::Mat> out;
  for (int f = 0; f < frames; ++f) {
    for (int i = 0; i < 7; ++i) world.step();  // between frames
    std::vector<cv::Mat> subframes;
    for (int k = 0; k < s.camera.blur_subframes; ++k) {
      world.step();
      subframes.push_back(renderer.render(world));
    }
    out.push_back(camera.expose(subframes, noise));
  }
  return out;
}

TEST(RenderDeterminism, SameSeedGivesByteIdenticalFrames) {
  const Scenario s = busyScenario(7);
  const EglContext first_context;
  const std::vector<cv::Mat> a = runFrames(s, first_context, 4);
  const EglContext second_context;  // a fresh context and renderer change nothing
  const std::vector<cv::Mat> b = runFrames(s, second_context, 4);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size());
    EXPECT_EQ(cv::norm(a[i], b[i], cv::NORM_INF), 0.0) << "frame " << i;
    EXPECT_GT(cv::norm(a[i], cv::NORM_INF), 200.0)
        << "frame " << i << " should show the light bars";
  }
  // Consecutive frames differ (the enemy moves), so the comparison above is not vacuous.
  EXPECT_GT(cv::norm(a[0], a[3], cv::NORM_L1), 0.0);
}

TEST(RenderDeterminism, AnotherSeedGivesOtherNoise) {
  const EglContext context;
  Scenario s = busyScenario(7);
  s.enemy.spin = {SpinProfile::Kind::Constant, 5.0};  // same motion for both seeds
  const std::vector<cv::Mat> a = runFrames(s, context, 1);
  s.seed = 8;
  const std::vector<cv::Mat> b = runFrames(s, context, 1);
  cv::Mat diff;
  cv::absdiff(a[0], b[0], diff);
  const double mean_diff = cv::mean(diff.reshape(1))[0];
  // Two independent N(0, 2) fields differ by |N(0, 2.83)| on average, about 2.3 DN, except
  // where the image clips at 0 or 255.
  EXPECT_GT(mean_diff, 1.0);
  EXPECT_LT(mean_diff, 3.0);
}

}  // namespace
}  // namespace sim
