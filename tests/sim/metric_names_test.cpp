// The one list of metric names (what `expect:` may name, the sweep tables' columns) is what
// a real run writes under `metrics` in result.json.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/run/result_file.hpp"
#include "sim/run/runner.hpp"
#include "sim/run/scenario_loader.hpp"

namespace fs = std::filesystem;

namespace {

TEST(MetricNames, AreTheKeysResultJsonWritesUnderMetrics) {
  const fs::path dir =
      fs::temp_directory_path() / ("aimloop_metric_names_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const sim::Scenario scenario = sim::loadScenario(
      std::string(AIMLOOP_SOURCE_DIR) + "/scenarios/smoke.yaml", {"duration=0.5"});
  sim::RunOptions options;
  options.tracker = sim::TrackerKind::InProcess;
  options.tracker_setup = sim::trackerSetupFor(scenario, "");
  options.out_dir = dir.string();
  const sim::RunResult result = sim::runScenario(scenario, options);
  const std::string path = (dir / "result.json").string();
  sim::writeJsonAtomically(path, sim::resultJson(scenario, options, result));
  const nlohmann::json written = nlohmann::json::parse(std::ifstream(path));
  fs::remove_all(dir);

  const nlohmann::json& metrics = written.at("metrics");
  std::set<std::string> keys;
  for (const auto& item : metrics.items()) keys.insert(item.key());
  const std::vector<std::string>& names = sim::metricNames();
  EXPECT_EQ(keys, std::set<std::string>(names.begin(), names.end()));
  EXPECT_EQ(keys.size(), names.size()) << "a name listed twice";
  // A real run: half a second at 100 fps, the enemy in view.
  EXPECT_DOUBLE_EQ(metrics.at("sim_seconds").get<double>(), 0.5);
  EXPECT_NEAR(metrics.at("frames").get<int>(), 50, 2);
  ASSERT_TRUE(metrics.at("detect_recall").is_number());
  EXPECT_GT(metrics.at("detect_recall").get<double>(), 0.5);
}

}  // namespace
