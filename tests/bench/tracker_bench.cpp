// One frame through the whole production tracker (detect + PnP + filters + aim) at
// 1280x1024 on one core, on a dark synthetic frame with one or two armors; and one IMU
// sample through the attitude EKF. Frames are drawn once, outside the timed loop.
#include <benchmark/benchmark.h>

#include "../tracker/synthetic_armor.hpp"
#include "tracker/pipeline/tracker.hpp"

namespace {

constexpr int64_t kImuPeriodNs = 1'000'000;     // 1 kHz
constexpr int64_t kFramePeriodNs = 10'000'000;  // 100 Hz

cv::Mat frameWithArmors(int count) {
  std::vector<synthetic::ArmorSpec> armors;
  for (int i = 0; i < count; ++i) {
    synthetic::ArmorSpec a;
    a.color = tracker::Color::Red;
    a.position_c = Eigen::Vector3d(-0.12 + 0.24 * i, 0.05, 4.0 + 0.1 * i);
    a.R_c_armor =
        synthetic::armorRotation((i ? -40 : 30) * synthetic::kDegToRad, 15 * synthetic::kDegToRad);
    armors.push_back(a);
  }
  return synthetic::renderArmors(synthetic::testCamera(), armors, 0.8, 2.0, 11).bgr;
}

tracker::TrackerConfig benchConfig() {
  tracker::TrackerConfig config = tracker::loadTrackerConfig(tracker::defaultTrackerConfigPath());
  config.camera = synthetic::testCamera();
  // The synthetic plates carry no sticker (the classifier drops them as no plate); its cost
  // is measured in tracker_detect_bench (classifyPlates, detectAndClassify).
  config.classifier.enabled = false;
  return config;
}

tracker::ImuSample levelSample(int64_t t_ns) {
  tracker::ImuSample s;
  s.t_ns = t_ns;
  s.accel = Eigen::Vector3d(0, 0, 9.81);
  return s;
}

void feedImu(tracker::Tracker& t, int64_t from_ns, int64_t to_ns) {
  for (int64_t ns = from_ns; ns <= to_ns; ns += kImuPeriodNs) t.onImu(levelSample(ns));
}

void wholeFrame(benchmark::State& state) {
  const cv::Mat frame = frameWithArmors(static_cast<int>(state.range(0)));
  tracker::Tracker tracker(benchConfig());
  int64_t t = 0;
  feedImu(tracker, 0, 500'000'000);
  t = 500'000'000;
  int commands = 0;
  tracker::StageTimesMs sum;  // per stage, to see where a frame's time goes
  for (auto _ : state) {
    state.PauseTiming();
    feedImu(tracker, t + kImuPeriodNs, t + kFramePeriodNs);
    t += kFramePeriodNs;
    state.ResumeTiming();
    const auto cmd = tracker.onFrame(frame, t - 3'000'000, t);
    commands += cmd.has_value();
    const tracker::StageTimesMs& ms = tracker.diagnostics().timing_ms;
    sum.detect += ms.detect;
    sum.pnp += ms.pnp;
    sum.filter += ms.filter;
    sum.aim += ms.aim;
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["detect_us"] = 1e3 * sum.detect / frames;
  state.counters["pnp_us"] = 1e3 * sum.pnp / frames;
  state.counters["filter_us"] = 1e3 * sum.filter / frames;
  state.counters["aim_us"] = 1e3 * sum.aim / frames;
  if (tracker.diagnostics().targets.size() != static_cast<size_t>(state.range(0)))
    state.SkipWithError("wrong number of armors solved");
  state.counters["targets"] = static_cast<double>(tracker.diagnostics().targets.size());
  state.counters["state"] = static_cast<double>(tracker.diagnostics().state);
}

void attitudeSample(benchmark::State& state) {
  tracker::AttitudeEkf ekf;
  int64_t t = 0;
  for (auto _ : state) {
    t += kImuPeriodNs;
    benchmark::DoNotOptimize(ekf.update(levelSample(t)));
  }
}

}  // namespace

BENCHMARK(wholeFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(attitudeSample)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
