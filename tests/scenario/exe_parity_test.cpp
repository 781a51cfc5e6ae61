// The same tracker binary in the loop: `--tracker exe:armor_tracker` (lockstep subprocess,
// real wire protocol over a pty, the simulated host clock) must play out exactly like
// `--tracker inproc` (the binary's frame loop in process).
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

const std::string kBin = AIMLOOP_BIN_DIR;
const std::string kScenarios = std::string(AIMLOOP_SOURCE_DIR) + "/scenarios/";

nlohmann::json runScenario(const std::string& scenario, const std::string& tracker,
                           const fs::path& out, const std::string& extra = "") {
  const Outcome o = runCommand(kBin + "/aimloop run " + scenario + " --quiet --tracker " + tracker +
                               " --out " + out.string() + " " + extra);
  EXPECT_LE(o.status, 1) << o.output;
  std::ifstream in(out / "result.json");
  return nlohmann::json::parse(in, nullptr, false);
}

// Every metric, bit for bit -- the vision ones come from the diagnostics the binary sends
// back with each ack -- and each shot's flight.
void expectSameLoop(const nlohmann::json& inproc, const nlohmann::json& exe) {
  EXPECT_EQ(inproc["metrics"], exe["metrics"]);
  EXPECT_EQ(inproc["shots"], exe["shots"]);
  EXPECT_GT(inproc["metrics"]["shots"].get<int>(), 0);
  for (const char* key :
       {"detect_recall", "keypoint_rms_px", "pnp_pos_rms_mm", "clock_map_error_max_us"})
    EXPECT_TRUE(exe["metrics"][key].is_number()) << key;
}

class ExeParityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aimloop_parity_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ExeParityTest, SmokeScenarioPlaysOutIdentically) {
  const std::string scenario = kScenarios + "smoke.yaml";
  const std::string exe = "exe:" + kBin + "/armor_tracker";
  expectSameLoop(runScenario(scenario, "inproc", dir_ / "inproc", "--set duration=1.5"),
                 runScenario(scenario, exe, dir_ / "exe", "--set duration=1.5"));
}

TEST_F(ExeParityTest, ArmorCvOnATranslatingTargetPlaysOutIdentically) {
  const std::string scenario = kScenarios + "regression/translate_cv.yaml";
  const std::string exe = "exe:" + kBin + "/armor_tracker";
  const std::string set = "--set duration=1.5 --set tracker.estimator=armor_cv";
  expectSameLoop(runScenario(scenario, "inproc", dir_ / "inproc", set),
                 runScenario(scenario, exe, dir_ / "exe", set));
}

// A host clock 123 s ahead and 150 ppm slow, over a jittery link: both find the same
// mapping from the same sync exchanges.
TEST_F(ExeParityTest, ClockDriftScenarioPlaysOutIdentically) {
  const std::string scenario = kScenarios + "regression/clock_drift.yaml";
  const std::string exe = "exe:" + kBin + "/armor_tracker";
  const std::string set = "--set duration=2.5";
  const nlohmann::json inproc = runScenario(scenario, "inproc", dir_ / "inproc", set);
  expectSameLoop(inproc, runScenario(scenario, exe, dir_ / "exe", set));
  EXPECT_LT(inproc["metrics"]["clock_map_error_max_us"].get<double>(), 1000.0);
}

TEST_F(ExeParityTest, ATrackerThatDiesFailsTheRunWithItsExitStatus) {
  const Outcome o =
      runCommand(kBin + "/aimloop run " + kScenarios +
                 "smoke.yaml --quiet --tracker exe:/bin/false --out " + (dir_ / "dead").string());
  EXPECT_EQ(o.status, 3) << o.output;
  EXPECT_NE(o.output.find("exited with status 1"), std::string::npos) << o.output;
}

TEST_F(ExeParityTest, AMissingTrackerBinaryIsBadInput) {
  const Outcome o = runCommand(kBin + "/aimloop run " + kScenarios +
                               "smoke.yaml --quiet --tracker exe:/nonexistent --out " +
                               (dir_ / "missing").string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("not an executable file"), std::string::npos) << o.output;
}

}  // namespace
