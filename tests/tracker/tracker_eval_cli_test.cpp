// tracker_eval as a process: bad input exits 2 naming what is wrong; a synthetic labelled
// set (exact ground-truth corners) is scored and written to eval.json and overlays.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "synthetic_armor.hpp"
#include "tracker/eval/plate_labels.hpp"

namespace {

namespace fs = std::filesystem;

class TrackerEvalCli : public testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("tracker_eval_cli_test_" + std::to_string(::getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "images");
    fs::create_directories(dir_ / "labels");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Exit status of tracker_eval with `args`; its stdout+stderr in output_.
  int run(const std::string& args) {
    const fs::path log = dir_ / "log.txt";
    const std::string cmd =
        std::string(AIMLOOP_BIN_DIR) + "/tracker_eval " + args + " > " + log.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    std::ifstream in(log);
    std::stringstream s;
    s << in.rdbuf();
    output_ = s.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // The synthetic plates carry no sticker, so the number classifier (rightly) drops them: the
  // detector alone is scored, through a config that turns the classifier off.
  std::string common() const {
    const fs::path config = dir_ / "no_classifier.yaml";
    std::ofstream(config) << "classifier:\n  enabled: false\n";
    return "--images " + (dir_ / "images").string() + " --labels " + (dir_ / "labels").string() +
           " --format sjtu4pt --config " + config.string() + " --out " + (dir_ / "out").string();
  }
  // Two plates, blue and red, in a dark frame; their exact corners as sjtu4pt labels.
  void writeSyntheticFrame(const std::string& stem) {
    const auto cam = synthetic::testCamera();
    synthetic::ArmorSpec blue, red;
    blue.position_c = {-0.4, 0.0, 3.0};
    red.color = tracker::Color::Red;
    red.position_c = {0.4, 0.1, 4.0};
    red.R_c_armor = synthetic::armorRotation(0.4);
    const auto frame = synthetic::renderArmors(cam, {blue, red}, 0.8, 1.0, 7);
    cv::imwrite((dir_ / "images" / (stem + ".png")).string(), frame.bgr);
    tracker::eval::writeSjtu4pt(
        (dir_ / "labels" / (stem + ".txt")).string(),
        {tracker::eval::plateFromCorners(tracker::eval::PlateColor::Blue, 3, frame.keypoints[0]),
         tracker::eval::plateFromCorners(tracker::eval::PlateColor::Red, 4, frame.keypoints[1])},
        frame.bgr.size());
  }
  std::string readOut(const std::string& name) const {
    std::ifstream in(dir_ / "out" / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
  std::string output_;
};

TEST_F(TrackerEvalCli, ScoresASyntheticSetAndWritesEvalJson) {
  writeSyntheticFrame("a");
  ASSERT_EQ(run(common()), 0) << output_;
  const std::string json = readOut("eval.json");
  EXPECT_NE(json.find("\"labels\": 2, \"matched\": 2, \"false_alarms\": 0"), std::string::npos)
      << json;
  EXPECT_NE(json.find("\"recall\": 1.0000, \"precision\": 1.0000"), std::string::npos) << json;
  EXPECT_NE(json.find("\"color_accuracy\": 1.0000"), std::string::npos) << json;
  EXPECT_NE(json.find("\"classifier\": {\"ran\": false"), std::string::npos) << json;
  // Exact labels: the detector's sub-pixel keypoints are well inside a pixel.
  const std::string key = "\"keypoint_error_px\": {\"median\": ";
  const size_t at = json.find(key);
  ASSERT_NE(at, std::string::npos);
  EXPECT_LT(std::stod(json.substr(at + key.size())), 0.7) << json.substr(at, 80);
  EXPECT_TRUE(fs::is_regular_file(dir_ / "out" / "worst" / "00_a.png"));
  EXPECT_NE(output_.find("recall 1.000  precision 1.000"), std::string::npos) << output_;

  // Only the enemy colour counts: one plate of each colour, one found.
  ASSERT_EQ(run(common() + " --enemy-color blue"), 0) << output_;
  EXPECT_NE(readOut("eval.json").find("\"labels\": 1, \"matched\": 1, \"false_alarms\": 0"),
            std::string::npos);
}

TEST_F(TrackerEvalCli, AMissingFolderExits2) {
  EXPECT_EQ(run("--images " + (dir_ / "nope").string() + " --labels " + (dir_ / "labels").string() +
                " --format sjtu4pt --out " + (dir_ / "out").string()),
            2);
  EXPECT_NE(output_.find((dir_ / "nope").string() + ": expected a folder"), std::string::npos)
      << output_;
}

TEST_F(TrackerEvalCli, AnImageWithoutItsLabelFileExits2) {
  writeSyntheticFrame("a");
  fs::copy_file(dir_ / "images" / "a.png", dir_ / "images" / "b.png");
  EXPECT_EQ(run(common()), 2);
  EXPECT_NE(output_.find("b.txt: expected the label file of image"), std::string::npos) << output_;
}

TEST_F(TrackerEvalCli, ABadLabelLineExits2NamingFileAndLine) {
  writeSyntheticFrame("a");
  std::ofstream(dir_ / "labels" / "a.txt", std::ios::app) << "4 0.5 0.5\n";
  EXPECT_EQ(run(common()), 2);
  EXPECT_NE(output_.find("a.txt:3: expected 9 fields"), std::string::npos) << output_;
}

TEST_F(TrackerEvalCli, BadOptionsExit2) {
  EXPECT_EQ(run(common() + " --enemy-color green"), 2);
  EXPECT_EQ(run("--images x --labels y --format yolo --out z"), 2);
  EXPECT_EQ(run(common() + " --config " + (dir_ / "none.yaml").string()), 2);
}

}  // namespace
