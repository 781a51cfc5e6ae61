// Armor detector on synthetic frames with exact ground truth (tests/tracker/synthetic_armor.hpp).
#include "tracker/perception/armor_detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "synthetic_armor.hpp"

namespace {

using synthetic::ArmorSpec;
using synthetic::kDegToRad;
using tracker::ArmorDetection;
using tracker::ArmorDetector;
using tracker::ArmorType;
using tracker::Color;

double keypointRmsPx(const std::array<cv::Point2f, 4>& a, const std::array<cv::Point2f, 4>& b) {
  double sum = 0;
  for (int i = 0; i < 4; ++i) sum += std::pow(a[i].x - b[i].x, 2) + std::pow(a[i].y - b[i].y, 2);
  return std::sqrt(sum / 4);
}

// A plate at distance d, off the optical axis a little, yawed, pitched back 15 deg.
ArmorSpec plateAt(double distance_m, double yaw_deg, ArmorType type, Color color,
                  double lateral_m = 0.0) {
  ArmorSpec a;
  a.type = type;
  a.color = color;
  a.position_c = Eigen::Vector3d(lateral_m, -0.05, distance_m);
  a.R_c_armor = synthetic::armorRotation(yaw_deg * kDegToRad, 15 * kDegToRad);
  return a;
}

// The largest yaw at which a large plate's centre ratio (4.18 cos yaw) still reads large.
constexpr double kLargeTypeUnambiguousYawDeg = 35.0;

struct SweepStats {
  int frames = 0;
  int detected = 0;
  int color_ok = 0;
  int type_checked = 0;
  int type_ok = 0;
  double worst_rms_px = 0;
  double sum_sq_rms = 0;
};

SweepStats sweep(double blur_sigma_px, double noise_sigma_dn,
                 const synthetic::BarStyle& style = {}) {
  const auto cam = synthetic::testCamera();
  ArmorDetector detector;
  SweepStats s;
  uint64_t seed = 1;
  for (double d : {1.0, 2.0, 3.5, 5.0, 8.0})
    for (double yaw : {-60.0, -30.0, 0.0, 30.0, 60.0})
      for (ArmorType type : {ArmorType::Small, ArmorType::Large})
        for (Color color : {Color::Red, Color::Blue}) {
          const double lateral =
              0.15 * d * std::sin(yaw * kDegToRad);  // spread over the image, deterministic
          const auto frame = synthetic::renderArmors(cam, {plateAt(d, yaw, type, color, lateral)},
                                                     blur_sigma_px, noise_sigma_dn, seed++, style);
          const auto found = detector.detect(frame.bgr);
          ++s.frames;
          if (found.size() != 1) {
            std::printf("  miss: d=%.1f yaw=%.0f %s %s -> %zu detections, %zu bars\n", d, yaw,
                        tracker::toString(type), tracker::toString(color), found.size(),
                        detector.lightBars().size());
            continue;
          }
          ++s.detected;
          s.color_ok += found[0].color == color;
          if (type == ArmorType::Small || std::abs(yaw) <= kLargeTypeUnambiguousYawDeg) {
            ++s.type_checked;
            s.type_ok += found[0].type == type;
          }
          const double rms = keypointRmsPx(found[0].keypoints, frame.keypoints[0]);
          if (rms > 0.45)
            std::printf("  d=%.1f yaw=%.0f %s %s: keypoint RMS %.3f px\n", d, yaw,
                        tracker::toString(type), tracker::toString(color), rms);
          s.worst_rms_px = std::max(s.worst_rms_px, rms);
          s.sum_sq_rms += rms * rms;
        }
  std::printf(
      "  %d/%d detected, color %d, type %d/%d, keypoint RMS: overall %.3f px, worst frame %.3f "
      "px\n",
      s.detected, s.frames, s.color_ok, s.type_ok, s.type_checked,
      std::sqrt(s.sum_sq_rms / std::max(1, s.detected)), s.worst_rms_px);
  return s;
}

TEST(ArmorDetector, SharpSweepDetectsEveryPlateWithSubPixelKeypoints) {
  const SweepStats s = sweep(0.0, 0.0);
  EXPECT_EQ(s.detected, s.frames);
  EXPECT_EQ(s.color_ok, s.detected);
  EXPECT_EQ(s.type_ok, s.type_checked);
  // 0.57 px at 5 m, yaw 60 deg (a 15 px bar): the core is cut at its own height before the
  // ends are refined, which moves the short bars of a large plate by about half a pixel.
  EXPECT_LE(s.worst_rms_px, 0.6);
}

// An unsaturated bar (one color channel lit, dimmer, halo barely brighter than the
// background), as a low-exposure render may give: measured on max(B, G, R).
TEST(ArmorDetector, UnsaturatedColoredBarsSweep) {
  synthetic::BarStyle style;
  style.white_core = false;
  style.core_level = 180;
  style.halo_level = 40;
  const SweepStats s = sweep(0.7, 2.0, style);
  EXPECT_EQ(s.detected, s.frames);
  EXPECT_EQ(s.color_ok, s.detected);
  EXPECT_EQ(s.type_ok, s.type_checked);
  EXPECT_LE(s.worst_rms_px, 0.6);
}

TEST(ArmorDetector, BlurredNoisySweepDetectsEveryPlate) {
  const SweepStats s = sweep(1.0, 3.0);
  EXPECT_EQ(s.detected, s.frames);
  EXPECT_EQ(s.color_ok, s.detected);
  EXPECT_EQ(s.type_ok, s.type_checked);
  EXPECT_LE(s.worst_rms_px, 1.0);
}

}  // namespace

namespace {

cv::Mat darkTestFrame() { return synthetic::darkFrame(synthetic::testCamera()); }

TEST(ArmorDetector, HarshBlurAndNoiseStillDetectsAtMidRange) {
  // 1.5 px blur, 6 DN noise: a soft, noisy camera. Looser bound: 1.0 px.
  const auto cam = synthetic::testCamera();
  ArmorDetector detector;
  double worst = 0;
  uint64_t seed = 100;
  for (double d : {2.0, 4.0, 6.0})
    for (double yaw : {-45.0, 0.0, 45.0}) {
      const auto frame = synthetic::renderArmors(
          cam, {plateAt(d, yaw, ArmorType::Small, Color::Red)}, 1.5, 6.0, seed++);
      const auto found = detector.detect(frame.bgr);
      ASSERT_EQ(found.size(), 1u) << "d=" << d << " yaw=" << yaw;
      EXPECT_EQ(found[0].color, Color::Red);
      worst = std::max(worst, keypointRmsPx(found[0].keypoints, frame.keypoints[0]));
    }
  std::printf("  harsh: worst keypoint RMS %.3f px\n", worst);
  EXPECT_LE(worst, 1.0);
}

TEST(ArmorDetector, OutputIsDeterministicAndConfidenceIsInRange) {
  const auto frame = synthetic::renderArmors(
      synthetic::testCamera(), {plateAt(3.0, 20, ArmorType::Small, Color::Blue)}, 1.0, 3.0, 7);
  ArmorDetector a, b;
  const auto ra = a.detect(frame.bgr), rb = b.detect(frame.bgr);
  ASSERT_EQ(ra.size(), 1u);
  ASSERT_EQ(rb.size(), 1u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(ra[0].keypoints[i].x, rb[0].keypoints[i].x);
    EXPECT_EQ(ra[0].keypoints[i].y, rb[0].keypoints[i].y);
  }
  EXPECT_GE(ra[0].confidence, 0.f);
  EXPECT_LE(ra[0].confidence, 1.f);
  EXPECT_EQ(ra[0].number, -1);
}

TEST(ArmorDetector, KeypointOrderIsTopLeftBottomLeftBottomRightTopRight) {
  const auto frame = synthetic::renderArmors(synthetic::testCamera(),
                                             {plateAt(2.0, 0, ArmorType::Large, Color::Red)});
  ArmorDetector detector;
  const auto found = detector.detect(frame.bgr);
  ASSERT_EQ(found.size(), 1u);
  const auto& k = found[0].keypoints;
  EXPECT_LT(k[0].y, k[1].y);  // left bar: top above bottom
  EXPECT_LT(k[3].y, k[2].y);  // right bar
  EXPECT_LT(k[0].x, k[3].x);  // left bar left of right bar
  EXPECT_LT(k[1].x, k[2].x);
  EXPECT_EQ(found[0].type, ArmorType::Large);
}

TEST(ArmorDetector, TwoArmorsInOneFrameAreBothFound) {
  const auto cam = synthetic::testCamera();
  ArmorSpec left = plateAt(4.0, 10, ArmorType::Small, Color::Blue, -0.6);
  ArmorSpec right = plateAt(3.0, -20, ArmorType::Large, Color::Red, 0.5);
  const auto frame = synthetic::renderArmors(cam, {left, right}, 0.8, 2.0, 3);
  ArmorDetector detector;
  const auto found = detector.detect(frame.bgr);
  ASSERT_EQ(found.size(), 2u);
  int matched = 0;
  for (const auto& f : found)
    for (size_t i = 0; i < frame.keypoints.size(); ++i)
      if (keypointRmsPx(f.keypoints, frame.keypoints[i]) < 0.5) {
        ++matched;
        EXPECT_EQ(f.color, i == 0 ? Color::Blue : Color::Red);
        EXPECT_EQ(f.type, i == 0 ? ArmorType::Small : ArmorType::Large);
      }
  EXPECT_EQ(matched, 2);
}

// A spinning robot shows two adjacent plates at +-45 deg: their inner bars must not be
// paired into a phantom armor across the robot's corner.
TEST(ArmorDetector, AdjacentPlatesOfOneRobotGiveTwoArmorsNotAPhantom) {
  const auto cam = synthetic::testCamera();
  const Eigen::Vector3d robot_center(0.1, 0.0, 4.0);
  const double radius = 0.25;
  std::vector<ArmorSpec> plates;
  for (double heading_deg : {-45.0, 45.0}) {
    const double h = heading_deg * kDegToRad;
    ArmorSpec a;
    a.color = Color::Red;
    // Plate centre on the robot's circle, facing outward (towards the camera side).
    a.position_c = robot_center + radius * Eigen::Vector3d(std::sin(h), 0.0, -std::cos(h));
    a.R_c_armor = synthetic::armorRotation(-h, 15 * kDegToRad);
    plates.push_back(a);
  }
  const auto frame = synthetic::renderArmors(cam, plates, 0.8, 2.0, 5);
  ArmorDetector detector;
  const auto found = detector.detect(frame.bgr);
  EXPECT_EQ(detector.lightBars().size(), 4u);
  ASSERT_EQ(found.size(), 2u);
  for (const auto& f : found) {
    const double best = std::min(keypointRmsPx(f.keypoints, frame.keypoints[0]),
                                 keypointRmsPx(f.keypoints, frame.keypoints[1]));
    EXPECT_LT(best, 0.6);
  }
}

TEST(ArmorDetector, SingleBarIsNotAnArmor) {
  cv::Mat img = darkTestFrame();
  synthetic::drawBar2d(img, {600, 480}, {600, 520}, 6, Color::Red);
  ArmorDetector detector;
  EXPECT_TRUE(detector.detect(img).empty());
  EXPECT_EQ(detector.lightBars().size(), 1u);
}

TEST(ArmorDetector, BarsOfDifferentColorsAreNotPaired) {
  cv::Mat img = darkTestFrame();
  synthetic::drawBar2d(img, {600, 480}, {600, 520}, 6, Color::Red);
  synthetic::drawBar2d(img, {700, 480}, {700, 520}, 6, Color::Blue);
  ArmorDetector detector;
  EXPECT_TRUE(detector.detect(img).empty());
  EXPECT_EQ(detector.lightBars().size(), 2u);
}

TEST(ArmorDetector, RoundLampsAreRejected) {
  cv::Mat img = darkTestFrame();
  synthetic::drawLamp(img, {500, 500}, 12, Color::Blue);
  synthetic::drawLamp(img, {580, 500}, 12, Color::Blue);
  synthetic::drawLamp(img, {900, 300}, 4, Color::Red);
  ArmorDetector detector;
  EXPECT_TRUE(detector.detect(img).empty());
  EXPECT_TRUE(detector.lightBars().empty());
}

TEST(ArmorDetector, WideAndWhiteLightSourcesAreRejected) {
  cv::Mat img = darkTestFrame();
  // A horizontal strip light and a wide panel, colored; then two white vertical tubes.
  synthetic::drawBar2d(img, {400, 300}, {700, 300}, 8, Color::Blue);
  synthetic::fillSupersampled(
      img, {{{{800, 600}, {1000, 600}, {1000, 700}, {800, 700}}, cv::Scalar(255, 200, 160)}});
  for (double x : {300.0, 380.0})
    synthetic::fillSupersampled(img, {{{{x - 3, 700}, {x - 3, 740}, {x + 3, 740}, {x + 3, 700}},
                                       cv::Scalar(250, 250, 250)}});
  ArmorDetector detector;
  EXPECT_TRUE(detector.detect(img).empty());
  EXPECT_TRUE(detector.lightBars().empty());
}

TEST(ArmorDetector, AColoredObjectOnABrightWallIsNoLight) {
  // Two red strips (R 200, G 60, B 60: vivid, as bright as an unsaturated bar) side by side:
  // on a dark frame they are a plate's bars, as a low-exposure camera would see them; on a
  // grey wall of 150 DN they do not outshine what surrounds them, so they are paint, not
  // lights.
  for (const double wall_dn : {0.0, 150.0}) {
    cv::Mat img = darkTestFrame();
    if (wall_dn > 0.0) img.setTo(cv::Scalar::all(wall_dn));
    for (double x : {560.0, 640.0})
      synthetic::fillSupersampled(img, {{{{x - 3, 480}, {x - 3, 520}, {x + 3, 520}, {x + 3, 480}},
                                         cv::Scalar(60, 60, 200)}});
    ArmorDetector detector;
    const auto armors = detector.detect(img);
    EXPECT_EQ(armors.size(), wall_dn > 0.0 ? 0u : 1u) << wall_dn;
    EXPECT_EQ(detector.lightBars().size(), wall_dn > 0.0 ? 0u : 2u) << wall_dn;
  }
}

// A white bar, 4 px wide and 40 px long, in the lens's color fringes (a pink rim on its left,
// a bluish one on its right) and a glow of `glow` (BGR) 3 px around, as koala's small
// bloomed bars look (docs/detector.md).
void drawWhiteBarInFringes(cv::Mat& img, double x, const cv::Scalar& glow) {
  const auto rect = [](double x0, double x1, double grow) {
    return std::vector<cv::Point2d>{
        {x0, 480 - grow}, {x0, 520 + grow}, {x1, 520 + grow}, {x1, 480 - grow}};
  };
  synthetic::fillSupersampled(img, {{rect(x - 5, x + 5, 3), glow},
                                    {rect(x - 2, x, 0), cv::Scalar(150, 140, 200)},
                                    {rect(x, x + 2, 0), cv::Scalar(170, 115, 115)},
                                    {rect(x - 1, x + 1, 0), cv::Scalar(255, 245, 255)}});
}

TEST(ArmorDetector, AWhiteBarInPinkAndBluishFringesHasTheColorOfItsGlow) {
  // Its lit pixels sum to as much blue as red; a red glow makes it red, a grey one no light.
  for (const bool red_glow : {true, false}) {
    cv::Mat img = darkTestFrame();
    for (double x : {560.0, 640.0})
      drawWhiteBarInFringes(img, x, red_glow ? cv::Scalar(0, 0, 50) : cv::Scalar::all(50));
    ArmorDetector detector;
    const auto armors = detector.detect(img);
    ASSERT_EQ(armors.size(), red_glow ? 1u : 0u) << red_glow;
    ASSERT_EQ(detector.lightBars().size(), red_glow ? 2u : 0u) << red_glow;
    if (!red_glow) continue;
    EXPECT_EQ(armors[0].color, Color::Red);
    for (const auto& bar : detector.lightBars()) EXPECT_LT(bar.color_contrast, -0.5f);
  }
}

TEST(ArmorDetector, PairWithAnotherBarBetweenIsRejected) {
  // Three same-color bars in a row: the outer pair encloses the middle bar. The two inner
  // pairs are legal, and each bar may serve one armor only.
  cv::Mat img = darkTestFrame();
  synthetic::drawBar2d(img, {500, 480}, {500, 520}, 6, Color::Blue);
  synthetic::drawBar2d(img, {600, 480}, {600, 520}, 6, Color::Red);
  synthetic::drawBar2d(img, {700, 480}, {700, 520}, 6, Color::Blue);
  ArmorDetector detector;
  EXPECT_TRUE(detector.detect(img).empty());  // blue pair encloses the red bar
  EXPECT_EQ(detector.lightBars().size(), 3u);
}

TEST(ArmorDetector, AShortGlowPieceBetweenTheBarsDoesNotBlockThePair) {
  // The bars' glow on a white sticker can make a short colored piece between them: 16 px
  // against 40 px bars (below the pair's length ratio) does not block the plate, a bar of
  // 30 px (one that could pair) does.
  for (const double middle_length : {16.0, 30.0}) {
    cv::Mat img = darkTestFrame();
    synthetic::drawBar2d(img, {560, 480}, {560, 520}, 6, Color::Red);
    synthetic::drawBar2d(img, {640, 480}, {640, 520}, 6, Color::Red);
    synthetic::drawBar2d(img, {600, 500 - middle_length / 2}, {600, 500 + middle_length / 2}, 4,
                         Color::Red);
    ArmorDetector detector;
    const auto armors = detector.detect(img);
    ASSERT_EQ(detector.lightBars().size(), 3u) << middle_length;
    if (middle_length < 24.0) {
      ASSERT_EQ(armors.size(), 1u);
      EXPECT_NEAR(armors[0].keypoints[0].x, 560.0, 1.0);
      EXPECT_NEAR(armors[0].keypoints[2].x, 640.0, 1.0);
    } else {
      // The outer pair encloses a bar it could pair with (inner pairs may be found).
      EXPECT_TRUE(std::none_of(armors.begin(), armors.end(), [](const auto& a) {
        return std::abs(a.keypoints[0].x - 560.f) < 2.f && std::abs(a.keypoints[2].x - 640.f) < 2.f;
      }));
    }
  }
}

TEST(ArmorDetector, ABarFarDimmerThanItsPartnerIsNotPaired) {
  // Unsaturated red bars (no white core) peaking at 240 DN and at 160 or 110 DN: a peak
  // ratio of 0.67 pairs, 0.46 (a glow piece or a reflection beside a bar) does not.
  for (const double dim_level : {160.0, 110.0}) {
    cv::Mat img = darkTestFrame();
    synthetic::BarStyle bright, dim;
    bright.white_core = dim.white_core = false;
    bright.core_level = 240;
    bright.halo_level = 150;
    dim.core_level = dim_level;
    dim.halo_level = 0.6 * dim_level;
    synthetic::drawBar2d(img, {560, 480}, {560, 520}, 6, Color::Red, bright);
    synthetic::drawBar2d(img, {640, 480}, {640, 520}, 6, Color::Red, dim);
    ArmorDetector detector;
    const auto armors = detector.detect(img);
    ASSERT_EQ(detector.lightBars().size(), 2u) << dim_level;
    EXPECT_EQ(armors.size(), dim_level > 140.0 ? 1u : 0u) << dim_level;
  }
}

TEST(ArmorDetector, APairWhoseCentreLineSlantsPast30DegIsNotAPlate) {
  // Two alike red bars 80 px apart, the right one lower by dy: the line joining their centres
  // is atan(dy / 80) off the bars' perpendicular. True plates stay under 26 deg (p99 of the
  // simulated labels); a bar and a floor glow below the robot read 35 (docs/detector.md).
  for (const double slant_deg : {25.0, 33.0}) {
    cv::Mat img = darkTestFrame();
    const float dy = static_cast<float>(80.0 * std::tan(slant_deg * kDegToRad));
    synthetic::drawBar2d(img, {560, 480}, {560, 520}, 6, Color::Red);
    synthetic::drawBar2d(img, {640, 480 + dy}, {640, 520 + dy}, 6, Color::Red);
    ArmorDetector detector;
    ASSERT_EQ(detector.detect(img).size(), slant_deg < 30.0 ? 1u : 0u) << slant_deg;
    ASSERT_EQ(detector.lightBars().size(), 2u) << slant_deg;
    tracker::DetectorParams old_limit;
    old_limit.pair.max_center_line_deviation_deg = 35.0;
    EXPECT_EQ(ArmorDetector(old_limit).detect(img).size(), 1u) << slant_deg;
  }
}

TEST(ArmorDetector, RejectsBadInputWithClearErrors) {
  ArmorDetector detector;
  EXPECT_THROW(detector.detect(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(detector.detect(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0))), std::invalid_argument);
  tracker::DetectorParams bad;
  bad.pair.max_small_center_ratio = 6.0;  // above max_large_center_ratio
  EXPECT_THROW(ArmorDetector{bad}, std::invalid_argument);
  bad = {};
  bad.light_bar.brightness_threshold = 300;
  EXPECT_THROW(ArmorDetector{bad}, std::invalid_argument);
  bad = {};
  bad.pair.min_peak_ratio = 1.5;
  EXPECT_THROW(ArmorDetector{bad}, std::invalid_argument);
}

}  // namespace
