// The adaptive lit level and core cut of the light-bar stage, and their config keys.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "synthetic_armor.hpp"
#include "tracker/core/strict_yaml.hpp"
#include "tracker/perception/armor_detector.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace {

using tracker::ArmorDetector;
using tracker::Color;
using tracker::LightBarFinder;

synthetic::ArmorSpec plateAt(double distance_m, double yaw_deg, Color color) {
  synthetic::ArmorSpec a;
  a.color = color;
  a.position_c = Eigen::Vector3d(0.0, -0.05, distance_m);
  a.R_c_armor = synthetic::armorRotation(yaw_deg * synthetic::kDegToRad, 15 * synthetic::kDegToRad);
  return a;
}

// Adds `level` DN to every channel: a normal-exposure background instead of a dark one.
cv::Mat brightened(const cv::Mat& bgr, int level) {
  cv::Mat out;
  bgr.convertTo(out, -1, 1.0, level);
  return out;
}

TEST(AdaptiveLightBar, LitLevelFollowsTheBackground) {
  const auto frame = synthetic::renderArmors(synthetic::testCamera(),
                                             {plateAt(3.0, 10, Color::Red)}, 0.8, 2.0, 21);
  LightBarFinder finder;
  finder.find(frame.bgr);
  // Dark frame (10 DN, 2 DN noise): the top percentile is a few DN above 10.
  EXPECT_NEAR(finder.backgroundLevel(), 12, 4);
  EXPECT_EQ(finder.litLevel(), finder.backgroundLevel() + 30);
  finder.find(brightened(frame.bgr, 100));
  // Background 110 DN: lit level 30 DN above it (2 DN noise: within 5 DN).
  EXPECT_NEAR(finder.backgroundLevel(), 110, 5);
  EXPECT_NEAR(finder.litLevel(), finder.backgroundLevel() + 30, 1);
}

// The same plate on a dark and on a bright (110 DN) background: found in both with the same
// default settings, keypoints within 0.8 px of the truth (the bright one has less contrast).
TEST(AdaptiveLightBar, OneSettingFindsPlatesOnDarkAndBrightBackgrounds) {
  const auto cam = synthetic::testCamera();
  ArmorDetector detector;
  for (int background : {0, 60, 100}) {
    for (double yaw : {-30.0, 0.0, 30.0}) {
      const auto frame =
          synthetic::renderArmors(cam, {plateAt(3.0, yaw, Color::Blue)}, 0.8, 2.0, 22);
      const auto found = detector.detect(brightened(frame.bgr, background));
      ASSERT_EQ(found.size(), 1u) << "background +" << background << " yaw " << yaw;
      EXPECT_EQ(found[0].color, Color::Blue);
      double worst = 0;
      for (int i = 0; i < 4; ++i)
        worst = std::max(worst, cv::norm(found[0].keypoints[i] - frame.keypoints[0][i]));
      EXPECT_LE(worst, 0.8) << "background +" << background << " yaw " << yaw;
    }
  }
}

// A wide glow around each bar (length / width of the glow below 1.6) joins nothing and
// does not hide the bars: the core is cut from its blob.
TEST(AdaptiveLightBar, BarsInsideAWideGlowAreFoundOnTheirCores) {
  cv::Mat img = synthetic::darkFrame(synthetic::testCamera());
  for (double x : {560.0, 700.0}) {
    // Red glow 26 px wide around a 40 px bar: the glow's blob is 1.5 times as long as wide.
    synthetic::fillSupersampled(img, {{{{x - 13, 480}, {x - 13, 520}, {x + 13, 520}, {x + 13, 480}},
                                       cv::Scalar(30, 30, 150)}});
    synthetic::drawBar2d(img, {x, 482}, {x, 518}, 5, Color::Red);
  }
  ArmorDetector detector;
  const auto found = detector.detect(img);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].color, Color::Red);
  EXPECT_NEAR(found[0].keypoints[0].x, 560, 1.0);
  EXPECT_NEAR(found[0].keypoints[3].x, 700, 1.0);
  EXPECT_NEAR(found[0].keypoints[1].y - found[0].keypoints[0].y, 36, 2.0);
}

// A white-cored bar with a thin colored rim keeps its color: white pixels do not vote.
TEST(AdaptiveLightBar, WhiteCoreWithThinColoredRimKeepsItsColor) {
  cv::Mat img = synthetic::darkFrame(synthetic::testCamera());
  for (double x : {560.0, 680.0}) {
    synthetic::fillSupersampled(
        img, {{{{x - 5, 476}, {x - 5, 524}, {x + 5, 524}, {x + 5, 476}}, cv::Scalar(255, 90, 40)}});
    synthetic::fillSupersampled(
        img, {{{{x - 4, 478}, {x - 4, 522}, {x + 4, 522}, {x + 4, 478}}, cv::Scalar::all(255)}});
  }
  ArmorDetector detector;
  const auto found = detector.detect(img);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].color, Color::Blue);
}

TEST(AdaptiveLightBar, ConfigKeysAreReadAndCheckedStrictly) {
  tracker::TrackerConfig config;
  tracker::applyTrackerConfig(
      YAML::Load("detector: {background_percentile: 98.5, lit_margin_dn: 25, "
                 "min_lit_level_dn: 40, max_lit_peak_fraction: 0.8, core_level: 0.4}"),
      "test.yaml", config);
  const auto& b = config.detector.light_bar;
  EXPECT_EQ(b.background_percentile, 98.5);
  EXPECT_EQ(b.lit_margin_dn, 25);
  EXPECT_EQ(b.min_lit_level_dn, 40);
  EXPECT_EQ(b.max_lit_peak_fraction, 0.8);
  EXPECT_EQ(b.core_level, 0.4);
  for (const std::string bad :
       {"detector: {core_level: 1.5}", "detector: {max_lit_peak_fraction: 0}",
        "detector: {background_percentile: 120}", "detector: {min_lit_level_dn: 0}",
        "detector: {lit_margin: 3}"}) {
    tracker::TrackerConfig c;
    EXPECT_THROW(tracker::applyTrackerConfig(YAML::Load(bad), "test.yaml", c), tracker::ConfigError)
        << bad;
  }
  // The shipped default is the adaptive one.
  const auto shipped =
      tracker::loadTrackerConfig(std::string(AIMLOOP_SOURCE_DIR) + "/tracker/config/default.yaml");
  EXPECT_EQ(shipped.detector.light_bar.brightness_threshold, 0);
}

}  // namespace
