// A tracker that is not ours in the loop: tools/simlink_client.py (docs/simlink.md's reference
// client, Python) through `--tracker exe:`. The gimbal starts turned away from the target;
// only the client's aim commands can bring it round, so shots that land on the robot prove
// the frames, the serial link, the client's clock and its commands all worked.
#include <cmath>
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

const std::string kSource = AIMLOOP_SOURCE_DIR;
const std::string kBin = AIMLOOP_BIN_DIR;
// 1.5 s of the smoke scenario with the gimbal 0.25 rad (14 deg) left of the enemy: at 3.5 m
// a shot from there passes the robot by about 0.9 m.
const std::string kSets = "--set duration=1.5 --set gimbal.yaw=0.25";

class SimlinkClientTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aimloop_simlink_client_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  nlohmann::json run(const std::string& name) {
    const fs::path out = dir_ / name;
    const Outcome o = runCommand(kBin + "/aimloop run " + kSource + "/scenarios/smoke.yaml --quiet --tracker exe:" +
                                 kSource + "/tools/simlink_client.py --out " + out.string() + " " + kSets);
    EXPECT_LE(o.status, 1) << o.output;  // 1: the smoke scenario's own expectations may fail
    std::ifstream log(out / "tracker.log");
    log_ = std::string(std::istreambuf_iterator<char>(log), {});
    std::ifstream in(out / "result.json");
    return nlohmann::json::parse(in, nullptr, false);
  }

  fs::path dir_;
  std::string log_;
};

TEST_F(SimlinkClientTest, ClientSteersTheGimbalOntoTheTargetAndHits) {
  const nlohmann::json r = run("client");
  ASSERT_FALSE(r.is_discarded()) << log_;
  const nlohmann::json& m = r["metrics"];
  EXPECT_EQ(r["tracker"], "exe");
  // Every frame of 1.5 s at 100 fps was delivered and acked (no drops in this scenario).
  EXPECT_GE(m["frames"].get<int>(), 148) << log_;
  EXPECT_LE(m["frames"].get<int>(), 150);
  // The client reported no diagnostics, so the vision metrics are null.
  EXPECT_TRUE(m["detect_recall"].is_null());
  // It fires only with the blob on its barrel line: shots at all mean the gimbal turned.
  const int shots = m["shots"].get<int>();
  EXPECT_GE(shots, 5) << log_;
  EXPECT_GE(m["hits"].get<int>(), 2) << log_;
  // And every shot went at the robot: none passes it by more than 0.3 m (from the start
  // yaw they would pass by ~0.9 m).
  for (const nlohmann::json& shot : r["shots"]) {
    if (shot["hit"].get<bool>()) continue;
    EXPECT_LT(shot["closest_approach_mm"].get<double>(), 300.0) << shot.dump();
  }
  // The client kept the MCU clock from sync replies (it logs how many it used).
  EXPECT_NE(log_.find("simlink_client: "), std::string::npos) << log_;
  EXPECT_EQ(log_.find(" 0 sync replies"), std::string::npos) << log_;
}

// Lockstep on simulated time: the same scenario and seed give the same loop, bit for bit,
// even with a tracker in another process and language.
TEST_F(SimlinkClientTest, RunsAreDeterministic) {
  const nlohmann::json a = run("a"), b = run("b");
  ASSERT_FALSE(a.is_discarded() || b.is_discarded()) << log_;
  EXPECT_EQ(a["metrics"], b["metrics"]);
  EXPECT_EQ(a["shots"], b["shots"]);
}

}  // namespace
