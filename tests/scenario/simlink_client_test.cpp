// A tracker that is not ours in the loop: tools/simlink_client.py (docs/simlink.md's reference
// client, Python) through `--tracker exe:`. The gimbal starts turned away from the target;
// only the client's aim commands can bring it round, so shots that land on the robot prove
// the frames, the serial link, the client's clock and its commands all worked.
#include <cmath>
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

const std::string kSource = AIMLOOP_SOURCE_DIR;
const std::string kBin = AIMLOOP_BIN_DIR;
// 1.5 s of the smoke scenario (at 640 x 512 px, to keep it quick) with the gimbal 0.35 rad
// (20 deg) left of the enemy. A client that fires without turning passes the robot by 524 to
// 1363 mm and never hits (measured); this one misses by at most 245 mm and hits.
const std::string kSets =
    "--set duration=1.5 --set gimbal.yaw=0.35 --set camera.width=640 --set camera.height=512";

class SimlinkClientTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aimloop_simlink_client_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  nlohmann::json run(const std::string& name) {
    const fs::path out = dir_ / name;
    const Outcome o = runCommand(kBin + "/aimloop run " + kSource +
                                 "/scenarios/smoke.yaml --quiet --tracker exe:" + kSource +
                                 "/tools/simlink_client.py --out " + out.string() + " " + kSets);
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
  EXPECT_EQ(m["frames"].get<int>(), 150) << log_;
  EXPECT_NE(log_.find("simlink_client: 150 frames"), std::string::npos) << log_;
  // The client reported no diagnostics, so the vision metrics are null.
  EXPECT_TRUE(m["detect_recall"].is_null());
  // It fires only with the blob within 40 mrad of its barrel line: shots at all mean the
  // gimbal turned (11 shots, 1 hit measured).
  EXPECT_GE(m["shots"].get<int>(), 8) << log_;
  EXPECT_GE(m["hits"].get<int>(), 1) << log_;
  // And every shot went at the robot: none passes it by more than 0.3 m.
  for (const nlohmann::json& shot : r["shots"]) {
    if (shot["hit"].get<bool>()) continue;
    EXPECT_LT(shot["closest_approach_mm"].get<double>(), 300.0) << shot.dump();
  }
  // The client kept the MCU clock from its 15 sync exchanges (one per 100 ms): MCU minus host
  // is -(2500 ms + 20 ppm drift, 30 us by the end) in this scenario, the jitter adds tens of us.
  EXPECT_NE(log_.find(" 15 sync replies"), std::string::npos) << log_;
  const size_t at = log_.find("mcu-host offset ");
  ASSERT_NE(at, std::string::npos) << log_;
  const double offset_ns = std::stod(log_.substr(at + std::string("mcu-host offset ").size()));
  EXPECT_NEAR(offset_ns, -2.5e9, 100e3) << log_;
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
