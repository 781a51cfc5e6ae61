// The aimloop CLI as a user runs it: exit statuses, messages for bad input, output files.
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

std::string aimloop() { return std::string(AIMLOOP_BIN_DIR) + "/aimloop"; }

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aimloop_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

struct BadInput {
  const char* label;
  const char* yaml;      // scenario text (nullptr: use `args` alone)
  const char* args;      // extra arguments
  const char* fragment;  // expected in the message
};

TEST_F(CliTest, BadInputExitsWithStatus2AndNamesTheProblem) {
  const BadInput cases[] = {
      {"unknown key", "duration: 1\nenemyy: {}\n", "", "unknown key \"enemyy\""},
      {"wrong type", "duration: fast\n", "", "duration"},
      {"negative duration", "duration: -1\n", "", "duration"},
      {"bad enum", "enemy: {type: tank}\n", "", "enemy.type"},
      {"unknown metric", "expect: {hitrate: \">= 0.5\"}\n", "", "expect.hitrate"},
      {"bad tracker key", "tracker: {estimatorr: armor_cv}\n", "", "estimatorr"},
      {"bad tracker value", "tracker: {estimator: kalman}\n", "", "estimator"},
      {"bad --set", "duration: 1\n", "--set enemy.spin.rate=fast", "enemy.spin.rate"},
      {"missing file", nullptr, "/nonexistent/x.yaml", "/nonexistent/x.yaml"},
      {"bogus EGL device", "duration: 0.1\n", "--egl-device 99", "--egl-device"},
      {"bad tracker option", "duration: 0.1\n", "--tracker magic", "--tracker"},
      {"bad video window", "duration: 0.1\n", "--video-window 2:1", "--video-window"},
  };
  for (const BadInput& c : cases) {
    std::string cmd = aimloop() + " run";
    if (c.yaml) cmd += " " + write("bad.yaml", c.yaml);
    cmd += std::string(" ") + c.args + " --out " + (dir_ / "out").string() + " --quiet";
    const Outcome o = runCommand(cmd);
    EXPECT_EQ(o.status, 2) << c.label << ": " << o.output;
    EXPECT_NE(o.output.find(c.fragment), std::string::npos) << c.label << ": " << o.output;
  }
}

TEST_F(CliTest, OpenLoopRunWritesResultAndPlayableVideo) {
  const std::string scenario = write("short.yaml", "extends: " + std::string(AIMLOOP_SOURCE_DIR) +
                                                       "/scenarios/smoke.yaml\nduration: 0.3\n"
                                                       "camera: {width: 320, height: 256}\n");
  const fs::path out = dir_ / "out";
  const Outcome o = runCommand(aimloop() + " run " + scenario +
                               " --tracker none --video --quiet --out " + out.string());
  ASSERT_EQ(o.status, 0) << o.output;
  std::ifstream in(out / "result.json");
  const nlohmann::json result = nlohmann::json::parse(in);
  EXPECT_EQ(result["passed"], true);
  EXPECT_EQ(result["metrics"]["frames"], 30);  // 0.3 s at 100 Hz, all delivered in time
  EXPECT_NEAR(result["metrics"]["sim_seconds"].get<double>(), 0.3, 1e-9);
  EXPECT_TRUE(result["timing"].contains("wall_seconds"));

  const Outcome probe = runCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 " +
      (out / "video.mp4").string());
  ASSERT_EQ(probe.status, 0) << probe.output;
  // Gimbal camera (320x256) and chase camera (320x256) side by side.
  EXPECT_NE(probe.output.find("640,256,30"), std::string::npos) << probe.output;
}

TEST_F(CliTest, VideoShowsTheChaseCameraBesideTheGimbalCameraAndLeavesMetricsAlone) {
  // Closed loop with the oracle (it shoots within the first second), with and without video.
  const std::string scenario = write("shots.yaml", "extends: " + std::string(AIMLOOP_SOURCE_DIR) +
                                                       "/scenarios/smoke.yaml\nduration: 1.0\n"
                                                       "camera: {width: 256, height: 200}\n");
  const std::string flags = " --tracker oracle --quiet --out ";
  const Outcome plain =
      runCommand(aimloop() + " run " + scenario + flags + (dir_ / "plain").string());
  const Outcome video =
      runCommand(aimloop() + " run " + scenario + " --video" + flags + (dir_ / "video").string());
  ASSERT_LE(plain.status, 1) << plain.output;
  ASSERT_EQ(video.status, plain.status) << video.output;
  const nlohmann::json a = nlohmann::json::parse(std::ifstream(dir_ / "plain" / "result.json"));
  const nlohmann::json b = nlohmann::json::parse(std::ifstream(dir_ / "video" / "result.json"));
  EXPECT_GT(a["metrics"]["shots"].get<int>(), 0);  // so tracers and hits were drawn
  EXPECT_EQ(a["metrics"], b["metrics"]);
  EXPECT_EQ(a["shots"], b["shots"]);
  EXPECT_FALSE(fs::exists(dir_ / "plain" / "video.mp4"));
  EXPECT_EQ(a["timing"]["chase_render_ms_median"].get<double>(), 0.0);
  EXPECT_GT(b["timing"]["chase_render_ms_median"].get<double>(), 0.0);

  const Outcome probe = runCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 " +
      (dir_ / "video" / "video.mp4").string());
  ASSERT_EQ(probe.status, 0) << probe.output;
  // 256 + 256 wide (the chase view is the camera size, width a multiple of 4), one video
  // frame per delivered camera frame.
  const std::string expected = "512,200," + std::to_string(b["metrics"]["frames"].get<int>());
  EXPECT_NE(probe.output.find(expected), std::string::npos)
      << probe.output << " expected " << expected;
}

TEST_F(CliTest, VideoOnFailKeepsTheVideoOnlyForFailingRunsAndHonoursTheWindow) {
  const std::string base =
      "extends: " + std::string(AIMLOOP_SOURCE_DIR) +
      "/scenarios/smoke.yaml\nduration: 0.3\ncamera: {width: 320, height: 256}\n";
  const std::string passing = write("pass.yaml", base);
  const std::string failing = write("fail.yaml", base + "expect: {frames: \">= 1000\"}\n");
  const std::string flags = " --tracker none --quiet --video-on-fail --video-window 0.1:0.2 --out ";
  EXPECT_EQ(runCommand(aimloop() + " run " + passing + flags + (dir_ / "pass").string()).status, 0);
  EXPECT_FALSE(fs::exists(dir_ / "pass" / "video.mp4"));
  EXPECT_EQ(runCommand(aimloop() + " run " + failing + flags + (dir_ / "fail").string()).status, 1);
  const Outcome probe = runCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames -of csv=p=0 " +
      (dir_ / "fail" / "video.mp4").string());
  ASSERT_EQ(probe.status, 0) << probe.output;
  EXPECT_EQ(std::stoi(probe.output), 10);  // frames delivered in [0.1, 0.2] s at 100 Hz
}

}  // namespace
