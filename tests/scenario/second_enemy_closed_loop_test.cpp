// The second enemy end to end: with the first robot behind us and the second in front, the
// tracker detects, tracks and hits the second (its hits in hits_second_enemy, every aim
// sample on it); with both in front, the shot log's robots add up to the metrics; a bad key
// is exit status 2 naming file and key; without it the new metrics are null.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "../support/run_command.hpp"
#include "../support/short_run.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kAimloop = std::string(AIMLOOP_BIN_DIR) + "/aimloop";
const std::string kStatic =
    std::string(AIMLOOP_SOURCE_DIR) + "/scenarios/regression/static_3m.yaml";
// The second robot 3 m ahead, standing still with armor 0 facing us (as static_3m's first).
const std::string kSecondAhead =
    "--set second_enemy.enabled=true --set second_enemy.position=[3,0] "
    "--set second_enemy.yaw=3.14159 --set second_enemy.spin.rate=0";

nlohmann::json resultOf(const std::string& extra, const fs::path& out) {
  return test_support::shortStaticRun(extra, out);
}

fs::path tempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("aimloop_second_enemy_" + name + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(SecondEnemyClosedLoop, WithTheFirstBehindUsTheTrackerEngagesTheSecond) {
  const fs::path dir = tempDir("alone");
  const nlohmann::json r = resultOf(kSecondAhead + " --set enemy.position=[-4,0]", dir);
  fs::remove_all(dir);
  const nlohmann::json& m = r["metrics"];
  // Every visible plate is the second robot's: the tracker's detections match them.
  ASSERT_TRUE(m["detect_recall"].is_number()) << m;
  EXPECT_GT(m["detect_recall"].get<double>(), 0.95);
  EXPECT_GT(m["detect_precision"].get<double>(), 0.95);
  EXPECT_LT(m["keypoint_rms_px"].get<double>(), 2.0);
  // Every hit is on the second robot; the first robot's HP is untouched.
  EXPECT_GT(m["hits"].get<int>(), 5);
  EXPECT_EQ(m["hits_second_enemy"], m["hits"]);
  EXPECT_TRUE(m["time_to_kill_s"].is_null());
  EXPECT_DOUBLE_EQ(m["track_share_second_enemy"].get<double>(), 1.0);
  EXPECT_EQ(m["target_switches"], 0);
  EXPECT_LT(m["aim_error_rms_mrad"].get<double>(), 25.0);  // as static_3m's bound (19.5) + margin
  for (const nlohmann::json& shot : r["shots"])
    if (shot["hit"].get<bool>()) {
      EXPECT_EQ(shot["robot"], 1);
      EXPECT_GE(shot["plate"].get<int>(), 4);
    }
}

TEST(SecondEnemyClosedLoop, WithBothInViewTheShotLogAndTheMetricsAgree) {
  const fs::path dir = tempDir("both");
  const nlohmann::json r = resultOf(
      "--set second_enemy.enabled=true --set second_enemy.position=[4.5,1.0] "
      "--set enemy.spin.rate=5",
      dir);
  fs::remove_all(dir);
  const nlohmann::json& m = r["metrics"];
  int on_first = 0, on_second = 0;
  for (const nlohmann::json& shot : r["shots"])
    if (shot["hit"].get<bool>()) (shot["robot"] == 1 ? on_second : on_first)++;
  EXPECT_EQ(m["hits"].get<int>(), on_first + on_second);
  EXPECT_EQ(m["hits_second_enemy"].get<int>(), on_second);
  EXPECT_GT(m["hits"].get<int>(), 3);
  ASSERT_TRUE(m["track_share_second_enemy"].is_number()) << m;
  EXPECT_GE(m["track_share_second_enemy"].get<double>(), 0.0);
  EXPECT_LE(m["track_share_second_enemy"].get<double>(), 1.0);
  EXPECT_GE(m["target_switches"].get<int>(), 0);
  std::printf("both in view: hits %d (second %d), share on second %.2f, switches %d\n",
              m["hits"].get<int>(), on_second, m["track_share_second_enemy"].get<double>(),
              m["target_switches"].get<int>());
}

TEST(SecondEnemyClosedLoop, WithoutItTheNewMetricsAreNullAndTheShotLogUnchanged) {
  const fs::path dir = tempDir("none");
  const nlohmann::json r = resultOf("", dir);
  fs::remove_all(dir);
  const nlohmann::json& m = r["metrics"];
  EXPECT_TRUE(m["hits_second_enemy"].is_null());
  EXPECT_TRUE(m["time_to_kill_second_s"].is_null());
  EXPECT_TRUE(m["target_switches"].is_null());
  EXPECT_TRUE(m["track_share_second_enemy"].is_null());
  ASSERT_GT(m["hits"].get<int>(), 5);
  for (const nlohmann::json& shot : r["shots"]) EXPECT_FALSE(shot.contains("robot"));
}

TEST(SecondEnemyClosedLoop, ABadKeyIsExitStatusTwoNamingFileAndKey) {
  const test_support::Outcome o = test_support::runCommand(
      kAimloop + " run " + kStatic + " --quiet --set second_enemy.color=blue --out " +
      tempDir("bad").string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("second_enemy: unknown key \"color\""), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("static_3m.yaml"), std::string::npos) << o.output;
}

}  // namespace
