// The detector on real camera frames (AIMLOOP_SHARED_DIR/realdata, see its README.md), scored
// by tracker_eval's library with the one default config for every camera: each labelled
// real set must reach the target, recall >= 0.9 and precision >= 0.95, with
// label-level keypoints and the right colour.
// Labels: the sets' own (pylabel_outpost) or this project's hand labels
// (tests/data/realdata_labels/README.md says how they were made).
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

#include "tracker/eval/detector_eval.hpp"
#include "tracker/perception/armor_detector.hpp"
#include "tracker/perception/pnp_solver.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace {

using tracker::eval::LabelFormat;

const std::string kRealData = std::string(AIMLOOP_SHARED_DIR) + "/realdata/";
const std::string kLabels = std::string(AIMLOOP_SOURCE_DIR) + "/tests/data/realdata_labels/";

constexpr double kTargetRecall = 0.9;
constexpr double kTargetPrecision = 0.95;

struct RealSet {
  const char* name;
  std::string images, labels;
  LabelFormat format;
  // Median keypoint error bound: about the glow's width where the bars are thin; the
  // large bloomed bars of rm_auto_aim_docs (20 px wide) leave more room between the
  // labelled glow tips and the bar's lit core.
  double keypoint_median_max_px;
};

const RealSet kSets[] = {
    {"pylabel_outpost", kRealData + "pylabel_outpost/resources/test_dataset/images",
     kRealData + "pylabel_outpost/resources/test_dataset/labels", LabelFormat::Pylabel, 2.5},
    {"rmoss", kRealData + "rmoss", kLabels + "rmoss", LabelFormat::Sjtu4pt, 2.5},
    {"irmv", kRealData + "irmv", kLabels + "irmv", LabelFormat::Sjtu4pt, 3.0},
    {"rm_auto_aim_docs", kRealData + "rm_auto_aim_docs", kLabels + "rm_auto_aim_docs",
     LabelFormat::Sjtu4pt, 4.5},
    {"neurons_rgb", kRealData + "neurons_rgb/JPEGImages", kLabels + "neurons_rgb",
     LabelFormat::Sjtu4pt, 3.0},
    {"koala", kRealData + "koala_ai_challenge/src/images/training/200each", kLabels + "koala",
     LabelFormat::Sjtu4pt, 2.5},
};

tracker::TrackerConfig defaultConfig() {
  return tracker::loadTrackerConfig(std::string(AIMLOOP_SOURCE_DIR) +
                                    "/tracker/config/default.yaml");
}

std::string fmtOr(const std::optional<double>& v) {
  return v ? std::to_string(*v) : std::string("none");
}

const RealSet& setNamed(const std::string& name) {
  for (const RealSet& set : kSets)
    if (set.name == name) return set;
  throw std::invalid_argument("no real set " + name);
}

// Both target colours are scored (the sets mix red and blue) and the colour must be right.
void expectDefaultConfigFindsThePlatesAndNothingElse(const RealSet& set) {
  cv::setNumThreads(1);
  tracker::eval::EvalOptions options;
  options.images_dir = set.images;
  options.labels_dir = set.labels;
  options.format = set.format;
  options.config = defaultConfig();
  options.timing_repeats = 1;  // the figures here are not timings
  const auto r = tracker::eval::evaluateDetector(options);
  std::printf(
      "  %s: %d plates, %d matched, %d false alarms: recall %s precision %s, "
      "keypoint median %s px p90 %s px, colour %d/%d\n",
      set.name, r.labels, r.matched, r.false_alarms, fmtOr(r.recall).c_str(),
      fmtOr(r.precision).c_str(), fmtOr(r.keypoint_median_px).c_str(),
      fmtOr(r.keypoint_p90_px).c_str(), r.color_correct, r.color_checked);
  ASSERT_GT(r.labels, 0);
  ASSERT_TRUE(r.recall.has_value());
  EXPECT_GE(*r.recall, kTargetRecall) << set.name;
  EXPECT_TRUE(r.false_alarms == 0 || *r.precision >= kTargetPrecision) << set.name;
  if (r.matched == 0) return;  // nothing found: no keypoints or colours to check
  ASSERT_TRUE(r.keypoint_median_px.has_value());
  EXPECT_LE(*r.keypoint_median_px, set.keypoint_median_max_px) << set.name;
  EXPECT_EQ(r.color_correct, r.color_checked) << set.name;
}

// One ctest per set (plain names, so that `ctest -R RealDataGate.Koala` picks one).
TEST(RealDataGate, PylabelOutpost) {
  expectDefaultConfigFindsThePlatesAndNothingElse(setNamed("pylabel_outpost"));
}
TEST(RealDataGate, Rmoss) { expectDefaultConfigFindsThePlatesAndNothingElse(setNamed("rmoss")); }
TEST(RealDataGate, Irmv) { expectDefaultConfigFindsThePlatesAndNothingElse(setNamed("irmv")); }
TEST(RealDataGate, RmAutoAimDocs) {
  expectDefaultConfigFindsThePlatesAndNothingElse(setNamed("rm_auto_aim_docs"));
}
TEST(RealDataGate, NeuronsRgb) {
  expectDefaultConfigFindsThePlatesAndNothingElse(setNamed("neurons_rgb"));
}
TEST(RealDataGate, Koala) { expectDefaultConfigFindsThePlatesAndNothingElse(setNamed("koala")); }

// A blue infantry "4" at roughly 3 m, 1280x720 in front of a bright wall (~130 DN), found
// with the default config at a plausible PnP distance, with its calibration.
TEST(RealDataDetector, RmossInfantryFourIsFoundAtAPlausibleDistance) {
  const cv::Mat img = cv::imread(kRealData + "rmoss/test.jpg", cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  tracker::ArmorDetector detector(defaultConfig().detector);
  const auto found = detector.detect(img);
  const tracker::ArmorDetection* plate = nullptr;
  for (const auto& f : found) {
    // The labelled plate (tests/data/realdata_labels/rmoss/test.txt) is centred near (624, 578).
    const cv::Point2f c =
        0.25f * (f.keypoints[0] + f.keypoints[1] + f.keypoints[2] + f.keypoints[3]);
    if (std::abs(c.x - 624) < 15 && std::abs(c.y - 578) < 15) plate = &f;
  }
  ASSERT_NE(plate, nullptr) << found.size() << " detections, none on the plate";
  EXPECT_EQ(plate->color, tracker::Color::Blue);
  EXPECT_EQ(plate->type, tracker::ArmorType::Small);

  tracker::CameraCalibration cam;  // rmoss/image_cam_calibration.yaml
  cam.width = 1280;
  cam.height = 720;
  cam.K = cv::Matx33d(1552.7, 0, 640, 0, 1537.9, 360, 0, 0, 1);
  const auto pose = tracker::PnpSolver(cam).solve(*plate);
  ASSERT_TRUE(pose.has_value());
  const double distance = pose->position_c.norm();
  std::printf("  rmoss: plate at %.2f m, reprojection %.2f px\n", distance,
              pose->reprojection_error_px);
  EXPECT_GT(distance, 2.0);
  EXPECT_LT(distance, 4.0);
  EXPECT_LT(pose->reprojection_error_px, 2.0);
}

}  // namespace
