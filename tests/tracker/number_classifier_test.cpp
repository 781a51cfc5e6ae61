// Number classifier hook: the plate patch warp, and clear errors for missing/bad models.
// No model ships, so the net itself is not run here.
#include "tracker/perception/number_classifier.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "synthetic_armor.hpp"

namespace {

using synthetic::ArmorSpec;
using synthetic::kDegToRad;
using tracker::ArmorDetection;
using tracker::NumberPatchParams;

// A plate with a bright vertical "1" (20 mm x 80 mm) at its centre, on a grey sticker.
struct PlateScene {
  cv::Mat bgr;
  ArmorDetection armor;
};

PlateScene plateWithStripe(double yaw_deg, double distance_m) {
  const auto cam = synthetic::testCamera();
  ArmorSpec a;
  a.position_c = Eigen::Vector3d(0.05, -0.02, distance_m);
  a.R_c_armor = synthetic::armorRotation(yaw_deg * kDegToRad, 15 * kDegToRad);
  PlateScene s{synthetic::darkFrame(cam), {}};
  synthetic::fillSupersampled(
      s.bgr, {{synthetic::projectRect(cam, a, 0, 0, 0.06, 0.06), cv::Scalar(40, 40, 40)},
              {synthetic::projectRect(cam, a, 0, 0, 0.01, 0.04), cv::Scalar(200, 200, 200)}});
  s.armor.keypoints = synthetic::drawArmor(s.bgr, cam, a);
  return s;
}

double columnMean(const cv::Mat& patch, int x0, int x1, int y0, int y1) {
  return cv::mean(patch(cv::Range(y0, y1), cv::Range(x0, x1)))[0];
}

TEST(NumberPatch, FrontalPlateGivesTheStickerCentredAndUpright) {
  const PlateScene s = plateWithStripe(0.0, 2.0);
  const NumberPatchParams p;
  const cv::Mat patch = tracker::warpNumberPatch(s.bgr, s.armor, p);
  ASSERT_EQ(patch.type(), CV_8UC1);
  ASSERT_EQ(patch.cols, p.width_px);
  ASSERT_EQ(patch.rows, p.height_px);
  // Stripe: 20 mm of the 81 mm kept (60% of 135 mm) -> ~5 of 20 columns at the centre;
  // 80 mm of the 110 mm kept (2 x 55 mm) -> rows ~4..24 of 28.
  const double centre = columnMean(patch, 9, 11, 6, 22);
  const double sides = 0.5 * (columnMean(patch, 0, 4, 6, 22) + columnMean(patch, 16, 20, 6, 22));
  const double above = columnMean(patch, 9, 11, 0, 2);
  std::printf("  frontal patch: centre %.0f DN, sides %.0f DN, above stripe %.0f DN\n", centre,
              sides, above);
  EXPECT_GT(centre, 180);
  EXPECT_NEAR(sides, 40, 10);
  EXPECT_LT(above, 60);
}

TEST(NumberPatch, YawedPlateGivesTheSamePatch) {
  const cv::Mat frontal =
      tracker::warpNumberPatch(plateWithStripe(0.0, 2.0).bgr, plateWithStripe(0.0, 2.0).armor);
  for (double yaw : {-45.0, 30.0}) {
    const PlateScene s = plateWithStripe(yaw, 3.0);
    const cv::Mat patch = tracker::warpNumberPatch(s.bgr, s.armor);
    cv::Mat diff;
    cv::absdiff(frontal, patch, diff);
    const double mean_diff = cv::mean(diff)[0];
    std::printf("  yaw %.0f: mean |patch - frontal| %.1f DN\n", yaw, mean_diff);
    EXPECT_LT(mean_diff, 8.0);  // resampling blur at the stripe edges only
  }
}

TEST(NumberPatch, CornersFollowTheBars) {
  ArmorDetection a;
  a.keypoints = {cv::Point2f(100, 90), cv::Point2f(100, 110), cv::Point2f(200, 110),
                 cv::Point2f(200, 90)};
  NumberPatchParams p;
  p.height_over_bar_length = 2.0;
  p.width_over_bar_spacing = 0.6;
  const auto c = tracker::numberPatchCorners(a, p);
  EXPECT_FLOAT_EQ(c[0].x, 120.f);
  EXPECT_FLOAT_EQ(c[0].y, 80.f);
  EXPECT_FLOAT_EQ(c[1].y, 120.f);
  EXPECT_FLOAT_EQ(c[2].x, 180.f);
  EXPECT_FLOAT_EQ(c[3].y, 80.f);
}

TEST(OnnxNumberClassifier, MissingModelIsAClearErrorNamingTheFile) {
  const std::string path = ::testing::TempDir() + "no_such_number_model.onnx";
  try {
    tracker::OnnxNumberClassifier classifier(path);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(OnnxNumberClassifier, GarbageModelIsAClearErrorNamingTheFile) {
  const std::string path = ::testing::TempDir() + "garbage_number_model.onnx";
  std::ofstream(path) << "this is not an ONNX protobuf";
  try {
    tracker::OnnxNumberClassifier classifier(path);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
