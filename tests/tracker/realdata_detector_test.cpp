// The detector on real camera frames (AIMLOOP_SHARED_DIR/realdata, see its README.md).
// Each camera gets its own brightness threshold, as on a robot: these frames are normal
// exposure (saturated bars among bright backgrounds), unlike the simulator's low exposure.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "tracker/perception/armor_detector.hpp"
#include "tracker/perception/pnp_solver.hpp"

namespace {

using tracker::ArmorDetection;
using tracker::ArmorDetector;
using tracker::Color;

const std::string kRealData = std::string(AIMLOOP_SHARED_DIR) + "/realdata/";

cv::Mat loadImage(const std::string& path) {
  cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  if (img.empty()) ADD_FAILURE() << "cannot read " << path;
  return img;
}

// pylabel: "cls cx cy w h x1 y1 ... x4 y4" normalised; points TL, BL, BR, TR.
std::vector<std::array<cv::Point2f, 4>> readPylabelPlates(const std::string& path, cv::Size size) {
  std::ifstream in(path);
  if (!in) ADD_FAILURE() << "cannot read " << path;
  std::vector<std::array<cv::Point2f, 4>> plates;
  double v[13];
  while (in >> v[0]) {
    for (int i = 1; i < 13; ++i) in >> v[i];
    std::array<cv::Point2f, 4> k;
    for (int i = 0; i < 4; ++i)
      k[i] = cv::Point2f(static_cast<float>(v[5 + 2 * i] * size.width),
                         static_cast<float>(v[6 + 2 * i] * size.height));
    plates.push_back(k);
  }
  return plates;
}

double keypointRmsPx(const std::array<cv::Point2f, 4>& a, const std::array<cv::Point2f, 4>& b) {
  double sum = 0;
  for (int i = 0; i < 4; ++i) sum += std::pow(a[i].x - b[i].x, 2) + std::pow(a[i].y - b[i].y, 2);
  return std::sqrt(sum / 4);
}

// The lab outpost frames: 1280x1024, bars saturated, bright shelves and a lamp around.
TEST(RealDataDetector, PylabelOutpostPlatesAreFoundWithLabelLevelKeypoints) {
  tracker::DetectorParams params;
  params.light_bar.brightness_threshold = 220;  // normal exposure: only saturated cores pass
  ArmorDetector detector(params);
  double sum_sq = 0;
  int plates = 0;
  for (int i = 0; i < 5; ++i) {
    char name[8];
    std::snprintf(name, sizeof name, "%02d", i);
    const std::string base = kRealData + "pylabel_outpost/resources/test_dataset/";
    const cv::Mat img = loadImage(base + "images/" + name + ".jpg");
    ASSERT_FALSE(img.empty());
    const auto labels = readPylabelPlates(base + "labels/" + name + ".txt", img.size());
    const auto found = detector.detect(img);
    // Every detection must be a labelled plate (nothing on shelves, lamps, reflections),
    // and every labelled plate detected.
    ASSERT_EQ(found.size(), labels.size()) << "frame " << name;
    for (const auto& label : labels) {
      double best = 1e9;
      const ArmorDetection* match = nullptr;
      for (const auto& f : found) {
        const double rms = keypointRmsPx(f.keypoints, label);
        if (rms < best) {
          best = rms;
          match = &f;
        }
      }
      ASSERT_NE(match, nullptr);
      std::printf("  frame %s: keypoint RMS vs label %.2f px (%s %s)\n", name, best,
                  tracker::toString(match->color), tracker::toString(match->type));
      EXPECT_EQ(match->color, Color::Blue);
      // Labels are hand-clicked on glowing bars; 3 px is about the glow's width here.
      EXPECT_LE(best, 3.0) << "frame " << name;
      sum_sq += best * best;
      ++plates;
    }
  }
  const double overall = std::sqrt(sum_sq / plates);
  std::printf("  pylabel: %d plates, overall keypoint RMS %.2f px\n", plates, overall);
  EXPECT_LE(overall, 2.5);
}

// A blue infantry "4" at roughly 3 m, 1280x720, with its calibration.
TEST(RealDataDetector, RmossInfantryFourIsFoundAtAPlausibleDistance) {
  const cv::Mat img = loadImage(kRealData + "rmoss/test.jpg");
  ASSERT_FALSE(img.empty());
  tracker::DetectorParams params;
  params.light_bar.brightness_threshold = 170;  // background up to ~130 DN
  ArmorDetector detector(params);
  const auto found = detector.detect(img);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].color, Color::Blue);
  EXPECT_EQ(found[0].type, tracker::ArmorType::Small);
  // The plate sits below the robot's "4" sticker near x = 620, y = 580.
  const cv::Point2f center = 0.25f * (found[0].keypoints[0] + found[0].keypoints[1] +
                                      found[0].keypoints[2] + found[0].keypoints[3]);
  EXPECT_NEAR(center.x, 624, 15);
  EXPECT_NEAR(center.y, 578, 15);

  tracker::CameraCalibration cam;  // rmoss/image_cam_calibration.yaml
  cam.width = 1280;
  cam.height = 720;
  cam.K = cv::Matx33d(1552.7, 0, 640, 0, 1537.9, 360, 0, 0, 1);
  const auto pose = tracker::PnpSolver(cam).solve(found[0]);
  ASSERT_TRUE(pose.has_value());
  const double distance = pose->position_c.norm();
  std::printf("  rmoss: plate at %.2f m (x %.2f, y %.2f, z %.2f), reprojection %.2f px, keypoints",
              distance, pose->position_c.x(), pose->position_c.y(), pose->position_c.z(),
              pose->reprojection_error_px);
  for (const auto& k : found[0].keypoints) std::printf(" (%.1f, %.1f)", k.x, k.y);
  std::printf("\n");
  EXPECT_GT(distance, 2.0);
  EXPECT_LT(distance, 4.0);
  EXPECT_LT(pose->reprojection_error_px, 2.0);
}

// Very dark 1280x574 frames of small robots far away, boxes only: precision is asserted
// (every detection inside a labelled armor box), recall is reported.
TEST(RealDataDetector, KoalaDetectionsLieInsideLabelledArmorBoxes) {
  tracker::DetectorParams params;
  params.light_bar.brightness_threshold = 235;  // blue-lit walls reach ~200 DN
  ArmorDetector detector(params);
  int boxes_total = 0, boxes_found = 0, detections = 0;
  for (const std::string name :
       {"blue_1_frame0000", "blue_2_frame0050", "red_1_frame0100", "red_2_frame0150"}) {
    const std::string base = kRealData + "koala_ai_challenge/src/images/training/200each/" + name;
    const cv::Mat img = loadImage(base + ".jpg");
    ASSERT_FALSE(img.empty());
    std::ifstream in(base + ".txt");
    ASSERT_TRUE(in.good()) << base << ".txt";
    std::vector<cv::Rect2f> boxes;
    int cls;
    float cx, cy, w, h;
    while (in >> cls >> cx >> cy >> w >> h)
      if (cls == 0)
        boxes.emplace_back((cx - w / 2) * img.cols, (cy - h / 2) * img.rows, w * img.cols,
                           h * img.rows);
    const auto found = detector.detect(img);
    std::vector<bool> hit(boxes.size(), false);
    for (const auto& f : found) {
      bool inside_some = false;
      for (size_t b = 0; b < boxes.size(); ++b) {
        // Box labels are loose by a pixel or two around tiny plates.
        const cv::Rect2f grown(boxes[b].x - 3, boxes[b].y - 3, boxes[b].width + 6,
                               boxes[b].height + 6);
        bool inside = true;
        for (const auto& k : f.keypoints) inside = inside && grown.contains(k);
        if (inside) {
          inside_some = true;
          hit[b] = true;
        }
      }
      EXPECT_TRUE(inside_some) << name << ": detection outside every armor box";
      const bool blue_frame = name.rfind("blue", 0) == 0;
      EXPECT_EQ(f.color, blue_frame ? Color::Blue : Color::Red) << name;
    }
    const int n_hit = static_cast<int>(std::count(hit.begin(), hit.end(), true));
    std::printf("  koala %s: %zu armor boxes, %d found, %zu detections, %zu light bars\n",
                name.c_str(), boxes.size(), n_hit, found.size(), detector.lightBars().size());
    boxes_total += static_cast<int>(boxes.size());
    boxes_found += n_hit;
    detections += static_cast<int>(found.size());
  }
  std::printf(
      "  koala: recall %d/%d boxes, %d detections (all inside boxes unless reported above)\n",
      boxes_found, boxes_total, detections);
  EXPECT_GE(detections, 1);  // the precision check above must have something to check
}

}  // namespace
