// Number classifier: the plate patch warp, its normalisation, clear errors for missing/bad
// models, and the shipped model (models/number_classifier.onnx) on held-out simulator crops
// (tests/data/classifier, cut by `aimloop dataset` from seed-7 runs it was not trained on).
#include "tracker/perception/number_classifier.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "synthetic_armor.hpp"
#include "tracker/pipeline/tracker_config.hpp"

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

TEST(NumberPatch, NormalisationGivesZeroMeanUnitSpread) {
  cv::Mat patch(28, 20, CV_8U);
  cv::randu(patch, 0, 255);
  const cv::Mat n = tracker::normalizeNumberPatch(patch);
  ASSERT_EQ(n.type(), CV_32F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(n, mean, stddev);
  EXPECT_NEAR(mean[0], 0.0, 1e-4);
  EXPECT_NEAR(stddev[0], 1.0, 1e-4);
  // A flat dark patch with 2 DN of noise stays faint: the spread is floored at 8 DN.
  cv::Mat flat(28, 20, CV_8U);
  cv::randn(flat, 20, 2);
  cv::meanStdDev(tracker::normalizeNumberPatch(flat), mean, stddev);
  EXPECT_LT(stddev[0], 0.3);
}

TEST(NumberClasses, NamesAndStickers) {
  EXPECT_STREQ(tracker::numberClassName(0), "sentry");
  EXPECT_STREQ(tracker::numberClassName(3), "3");
  EXPECT_STREQ(tracker::numberClassName(tracker::kOutpostClass), "outpost");
  EXPECT_STREQ(tracker::numberClassName(tracker::kNegativeClass), "negative");
  EXPECT_STREQ(tracker::numberClassName(-1), "unknown");
  EXPECT_EQ(tracker::numberClassOfSticker(8), tracker::kBaseClass);  // base-large is base
  EXPECT_EQ(tracker::numberClassOfSticker(5), 5);
  EXPECT_THROW(tracker::numberClassOfSticker(9), std::invalid_argument);
}

TEST(ShippedNumberModel, IsSmall) {
  const std::string path = tracker::defaultNumberModelPath();
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  EXPECT_LT(std::filesystem::file_size(path), 1u << 20);
}

// 12 crops per class (9 classes), sampled by tools/sample_classifier_crops.py from the held-out
// split. Bounds: the full split scores 0.9995 (1 error in 2056, docs/classifier.md), so even
// 2 errors here would be far outside it; each class (the outpost icon included) must keep 11.
TEST(ShippedNumberModel, ClassifiesHeldOutSimulatorCrops) {
  const std::string dir = std::string(AIMLOOP_SOURCE_DIR) + "/tests/data/classifier/";
  std::ifstream index(dir + "heldout.csv");
  ASSERT_TRUE(index.good());
  std::string line;
  std::getline(index, line);  // header
  std::vector<cv::Mat> patches;
  std::vector<int> truth;
  while (std::getline(index, line)) {
    std::stringstream row(line);
    std::string file, cls;
    std::getline(row, file, ',');
    std::getline(row, cls, ',');
    patches.push_back(cv::imread(dir + file, cv::IMREAD_GRAYSCALE));
    ASSERT_FALSE(patches.back().empty()) << file;
    truth.push_back(std::stoi(cls));
  }
  ASSERT_EQ(patches.size(), 108u);
  tracker::OnnxNumberClassifier classifier(tracker::defaultNumberModelPath());
  const auto results = classifier.classifyPatches(patches);
  int correct = 0, plates_rejected = 0, negatives_kept = 0;
  std::vector<int> correct_per_class(tracker::kNegativeClass + 1, 0);
  for (std::size_t i = 0; i < results.size(); ++i) {
    correct += results[i].number == truth[i];
    correct_per_class.at(truth[i]) += results[i].number == truth[i];
    const bool negative = results[i].number == tracker::kNegativeClass;
    plates_rejected += truth[i] != tracker::kNegativeClass && negative;
    negatives_kept += truth[i] == tracker::kNegativeClass && !negative;
  }
  std::printf("  %d of %zu right; plates called negative %d, negatives kept %d\n", correct,
              results.size(), plates_rejected, negatives_kept);
  EXPECT_GE(correct, 106);  // >= 98 %
  EXPECT_LE(plates_rejected, 1);
  EXPECT_LE(negatives_kept, 1);
  for (int c = 0; c <= tracker::kNegativeClass; ++c)
    EXPECT_GE(correct_per_class[c], 11) << tracker::numberClassName(c);
}

// The batch path (all plates of a frame in one forward pass) gives what one-by-one gives.
TEST(ShippedNumberModel, BatchEqualsOneByOne) {
  const PlateScene a = plateWithStripe(0.0, 2.0), b = plateWithStripe(30.0, 3.0);
  tracker::OnnxNumberClassifier classifier(tracker::defaultNumberModelPath());
  const auto both = classifier.classify(a.bgr, {a.armor, a.armor});
  const auto one = classifier.classify(b.bgr, {b.armor});
  const auto batch = classifier.classify(b.bgr, {a.armor, b.armor});
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].number, both[1].number);
  EXPECT_FLOAT_EQ(both[0].score, both[1].score);
  EXPECT_EQ(batch[1].number, one[0].number);
  EXPECT_NEAR(batch[1].score, one[0].score, 1e-5);
}

}  // namespace
