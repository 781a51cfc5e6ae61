// Calibration files and plate PnP of `aimloop realism`.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sim/realism/calibration.hpp"
#include "sim/realism/plate_pose.hpp"
#include "tracker/core/strict_yaml.hpp"

namespace fs = std::filesystem;

namespace sim::realism {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(RealismCalibration, ReadsTheRmossFile) {
  const Calibration c = readCalibration(std::string(AIMLOOP_SHARED_DIR) +
                                        "/realdata/rmoss/image_cam_calibration.yaml");
  EXPECT_EQ(c.image_size, cv::Size(1280, 720));
  EXPECT_DOUBLE_EQ(c.K(0, 0), 1552.7);
  EXPECT_DOUBLE_EQ(c.K(1, 1), 1537.9);
  EXPECT_DOUBLE_EQ(c.K(0, 2), 640.0);
  EXPECT_DOUBLE_EQ(c.K(1, 2), 360.0);
  EXPECT_EQ(c.distortion.cols, 5);
  EXPECT_EQ(cv::countNonZero(c.distortion), 0);
}

TEST(RealismCalibration, ReadsOpenCvFileStorageYaml) {
  const std::string path = writeFile("ocv.yaml",
                                     "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
                                     "camera_matrix: !!opencv-matrix\n  rows: 3\n  cols: 3\n"
                                     "  dt: d\n  data: [500, 0, 320, 0, 510, 240, 0, 0, 1]\n");
  const Calibration c = readCalibration(path);
  EXPECT_DOUBLE_EQ(c.K(1, 1), 510.0);
  EXPECT_EQ(cv::countNonZero(c.distortion), 0);
  fs::remove(path);
}

void expectError(const std::string& text, const std::string& key_fragment) {
  const std::string path = writeFile("bad.yaml", text);
  try {
    readCalibration(path);
    ADD_FAILURE() << "no error for " << text;
  } catch (const tracker::ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(key_fragment), std::string::npos) << e.what();
  }
  fs::remove(path);
}

TEST(RealismCalibration, BadFilesNameTheKey) {
  expectError("image_width: 640\n", "camera_matrix");
  expectError("camera_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0]}\n",
              "camera_matrix.data: expected 9 numbers, got 8");
  expectError("camera_matrix: {data: [-1, 0, 0, 0, 1, 0, 0, 0, 1]}\n", "fx, fy > 0");
  expectError(
      "camera_matrix: {data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}\n"
      "distortion_coefficients: {data: [0, 0, x]}\n",
      "distortion_coefficients.data");
  expectError("image_width: -3\ncamera_matrix: {data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}\n",
              "image_width");
  EXPECT_THROW(readCalibration("/nonexistent/calib.yaml"), tracker::ConfigError);
}

TEST(RealismCalibration, NominalAndScaled) {
  // 8 mm on a 7.2 mm wide (1/1.8") sensor, 1280 px: f = 1422.2 px.
  const Calibration c = nominalCalibration({1280, 1024}, 8.0, 7.2);
  EXPECT_NEAR(c.K(0, 0), 1422.22, 0.01);
  EXPECT_DOUBLE_EQ(c.K(0, 2), 639.5);
  const Calibration half = scaledTo(c, {640, 512});
  EXPECT_NEAR(half.K(0, 0), 711.11, 0.01);
  EXPECT_DOUBLE_EQ(half.K(0, 2), 319.5);
  EXPECT_DOUBLE_EQ(half.K(1, 2), 255.5);
}

TEST(RealismCalibration, NominalFileMakesOnePerImage) {
  const std::string path =
      writeFile("nominal.yaml", "nominal: {focal_mm: 8, sensor_width_mm: 7.2}\n");
  const Calibration c = scaledTo(readCalibration(path), {640, 480});
  EXPECT_NEAR(c.K(0, 0), 711.11, 0.01);
  EXPECT_NEAR(c.K(1, 1), 711.11, 0.01);
  EXPECT_DOUBLE_EQ(c.K(1, 2), 239.5);
  fs::remove(path);
  expectError("nominal: {focal_mm: 8}\n", "nominal.sensor_width_mm");
  expectError("nominal: {focal_mm: 8, sensor_width_mm: 7.2, fov: 3}\n", "nominal.fov");
}

TEST(RealismPose, RecoversAKnownPose) {
  const cv::Matx33d K(1552.7, 0, 640, 0, 1537.9, 360, 0, 0, 1);
  PlatePose truth;
  const double yaw = 0.4;  // plate turned 23 deg about the camera's y
  truth.R = cv::Matx33d(std::cos(yaw), 0, std::sin(yaw), 0, 1, 0, -std::sin(yaw), 0, std::cos(yaw));
  truth.t = cv::Vec3d(0.2, 0.1, 3.0);
  for (tracker::ArmorType type : {tracker::ArmorType::Small, tracker::ArmorType::Large}) {
    const std::array<cv::Point2d, 4> tips = projectTips(truth, type, K);
    std::array<cv::Point2f, 4> corners;
    for (size_t i = 0; i < 4; ++i) corners[i] = cv::Point2f(tips[i]);
    const PlatePose pose = solvePlatePose(corners, type, K, cv::Mat::zeros(1, 5, CV_64F));
    EXPECT_LT(cv::norm(pose.t - truth.t), 2e-3);  // float corners: ~1e-4 px
    EXPECT_NEAR(pose.viewAngle(), truth.viewAngle(), 2e-3);
    EXPECT_LT(pose.reprojection_px, 1e-3);
  }
  EXPECT_EQ(armorTypeForSticker(1), tracker::ArmorType::Large);
  EXPECT_EQ(armorTypeForSticker(8), tracker::ArmorType::Large);
  EXPECT_EQ(armorTypeForSticker(3), tracker::ArmorType::Small);
}

}  // namespace
}  // namespace sim::realism
