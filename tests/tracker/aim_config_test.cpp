// The tracker config's latencies: the compute and command latencies are configured, the
// camera's is measured (Tracker::onFrame), and the old capture-to-command key is refused
// with a message that says what replaced it.
#include <gtest/gtest.h>

#include <string>

#include <yaml-cpp/yaml.h>

#include "tracker/core/strict_yaml.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace {

using tracker::TrackerConfig;

// The message of the ConfigError that applying `yaml` raises; "" (and a failure) if none.
std::string configErrorOf(const char* yaml) {
  TrackerConfig c;
  try {
    tracker::applyTrackerConfig(YAML::Load(yaml), "/cfg/t.yaml", c);
  } catch (const tracker::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for " << yaml;
  return "";
}

TEST(AimConfig, LatenciesFromTheDefaultFile) {
  const TrackerConfig c = tracker::loadTrackerConfig(tracker::defaultTrackerConfigPath());
  EXPECT_DOUBLE_EQ(c.aim.compute_latency, 0.002);
  EXPECT_DOUBLE_EQ(c.aim.command_latency, 0.002);
  EXPECT_DOUBLE_EQ(TrackerConfig{}.aim.compute_latency, 0.002);  // the struct agrees
  EXPECT_DOUBLE_EQ(c.aim.shot_delay, 0.010);
  EXPECT_DOUBLE_EQ(TrackerConfig{}.aim.shot_delay, 0.010);
}

TEST(AimConfig, ShotDelayInMillisecondsAndChecked) {
  TrackerConfig c;
  tracker::applyTrackerConfig(YAML::Load("aim: {shot_delay_ms: 25}"), "/cfg/t.yaml", c);
  EXPECT_DOUBLE_EQ(c.aim.shot_delay, 0.025);
  const std::string what = configErrorOf("aim: {shot_delay_ms: -1}");
  EXPECT_NE(what.find("aim.shot_delay_ms"), std::string::npos) << what;
}

TEST(AimConfig, ComputeLatencyInMilliseconds) {
  TrackerConfig c;
  tracker::applyTrackerConfig(YAML::Load("aim: {compute_latency_ms: 3.5}"), "/cfg/t.yaml", c);
  EXPECT_DOUBLE_EQ(c.aim.compute_latency, 0.0035);
}

TEST(AimConfig, TheOldProcessingLatencyKeyNamesItsReplacement) {
  const std::string what = configErrorOf("aim: {processing_latency_ms: 5}");
  EXPECT_NE(what.find("/cfg/t.yaml"), std::string::npos) << what;
  EXPECT_NE(what.find("aim.processing_latency_ms"), std::string::npos) << what;
  EXPECT_NE(what.find("compute_latency_ms"), std::string::npos) << what;
}

}  // namespace
