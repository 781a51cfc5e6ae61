// Determinism of the whole closed loop, through the CLI as CI runs it: the same scenario
// and seed must give bit-identical metrics (render, detection, filters, projectiles), and a
// different seed must change them (otherwise the seed would not reach the noise streams).
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "../support/run_command.hpp"

namespace fs = std::filesystem;

namespace {

using test_support::Outcome;
using test_support::runCommand;

class DeterminismTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aimloop_determinism_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // Short, but with everything that draws noise or branches on it: a spinning, strafing
    // target (detection, both filters' switching), shots (shooter noise), IMU noise.
    scenario_ = (dir_ / "short.yaml").string();
    std::ofstream(scenario_) << "extends: " << AIMLOOP_SOURCE_DIR << "/scenarios/smoke.yaml\n"
                             << "duration: 1.0\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs the scenario into dir_/name and returns result.json's `metrics`.
  nlohmann::json metrics(const std::string& name, const std::string& extra_args = "") {
    const fs::path out = dir_ / name;
    const Outcome o = runCommand(std::string(AIMLOOP_BIN_DIR) + "/aimloop run " + scenario_ +
                                 " --quiet --out " + out.string() + " " + extra_args);
    EXPECT_EQ(o.status, 0) << o.output;
    std::ifstream in(out / "result.json");
    if (!in) {
      ADD_FAILURE() << "no result.json in " << out;
      return nullptr;
    }
    return nlohmann::json::parse(in).at("metrics");
  }

  fs::path dir_;
  std::string scenario_;
};

TEST_F(DeterminismTest, SameSeedGivesIdenticalMetricsAndAnotherSeedChangesThem) {
  const nlohmann::json first = metrics("first");
  const nlohmann::json second = metrics("second");
  ASSERT_TRUE(first.is_object());
  // The run must have done something worth comparing: frames seen and shots fired.
  EXPECT_EQ(first.at("frames"), 100);
  ASSERT_TRUE(first.at("shots").is_number());
  EXPECT_GT(first.at("shots").get<int>(), 0);
  // Exact equality of every value, doubles included (nlohmann compares them bit for bit).
  EXPECT_EQ(first, second) << "first:  " << first.dump() << "\nsecond: " << second.dump();

  const nlohmann::json reseeded = metrics("seed2", "--set seed=2");
  ASSERT_TRUE(reseeded.is_object());
  EXPECT_NE(first, reseeded);
  // Noise-driven figures in particular must move, not just one incidental value.
  EXPECT_NE(first.at("keypoint_rms_px"), reseeded.at("keypoint_rms_px"));
  EXPECT_NE(first.at("attitude_rms_deg"), reseeded.at("attitude_rms_deg"));
}

}  // namespace
