// The same tracker binary in the loop: `--tracker exe:armor_tracker` (lockstep subprocess,
// real wire protocol over a pty) must play out exactly like `--tracker inproc`.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/run_command.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

using test_support::Outcome;
using test_support::runCommand;

const std::string kBin = AIMLOOP_BIN_DIR;
const std::string kScenarios = std::string(AIMLOOP_SOURCE_DIR) + "/scenarios/";

nlohmann::json runScenario(const std::string& scenario, const std::string& tracker, const fs::path& out,
                           const std::string& extra = "") {
  const Outcome o = runCommand(kBin + "/aimloop run " + scenario + " --quiet --tracker " + tracker + " --out " +
                               out.string() + " " + extra);
  EXPECT_LE(o.status, 1) << o.output;
  std::ifstream in(out / "result.json");
  return nlohmann::json::parse(in, nullptr, false);
}

// Everything the loop itself decides: frames, shots, hits and each shot's flight. (The
// vision metrics need the tracker's internal diagnostics, which a subprocess keeps.)
void expectSameLoop(const nlohmann::json& inproc, const nlohmann::json& exe) {
  for (const char* key : {"frames", "sim_seconds", "shots", "hits", "hit_rate", "time_to_kill_s"})
    EXPECT_EQ(inproc["metrics"][key], exe["metrics"][key]) << key;
  EXPECT_EQ(inproc["shots"], exe["shots"]);
  EXPECT_GT(inproc["metrics"]["shots"].get<int>(), 0);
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
  expectSameLoop(runScenario(scenario, "inproc", dir_ / "inproc", set), runScenario(scenario, exe, dir_ / "exe", set));
}

TEST_F(ExeParityTest, ATrackerThatDiesFailsTheRunWithItsExitStatus) {
  const Outcome o = runCommand(kBin + "/aimloop run " + kScenarios + "smoke.yaml --quiet --tracker exe:/bin/false --out " +
                               (dir_ / "dead").string());
  EXPECT_EQ(o.status, 3) << o.output;
  EXPECT_NE(o.output.find("exited with status 1"), std::string::npos) << o.output;
}

TEST_F(ExeParityTest, AMissingTrackerBinaryIsBadInput) {
  const Outcome o = runCommand(kBin + "/aimloop run " + kScenarios + "smoke.yaml --quiet --tracker exe:/nonexistent --out " +
                               (dir_ / "missing").string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("not an executable file"), std::string::npos) << o.output;
}

}  // namespace
