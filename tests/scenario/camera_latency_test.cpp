// The camera's latency is measured, not configured: the tracker leads its aim from each
// frame's delivery, so a camera 60 ms slow (the tracker's config unchanged) still hits a
// spinning robot that a lead fixed at 3 ms misses (0.29 of 17 shots on seed 1 before).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/run/runner.hpp"
#include "sim/run/scenario_loader.hpp"

namespace {

nlohmann::json metricsWithCameraLatency(double latency_ms) {
  const sim::Scenario scenario =
      sim::loadScenario(std::string(AIMLOOP_SOURCE_DIR) + "/scenarios/regression/spin_5rads.yaml",
                        {"duration=2.5", "camera.latency_ms=" + std::to_string(latency_ms)});
  sim::RunOptions options;
  options.tracker_setup = sim::trackerSetupFor(scenario, "");
  return sim::runScenario(scenario, options).metrics;
}

TEST(CameraLatency, ASlowCameraNeedsNoTrackerSetting) {
  const nlohmann::json fast = metricsWithCameraLatency(3.0);
  const nlohmann::json slow = metricsWithCameraLatency(60.0);
  EXPECT_GE(fast.at("shots").get<int>(), 10);
  EXPECT_GE(slow.at("shots").get<int>(), 10);
  EXPECT_GE(fast.at("hit_rate").get<double>(), 0.9);
  EXPECT_GE(slow.at("hit_rate").get<double>(), 0.9);
}

}  // namespace
