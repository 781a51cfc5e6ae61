// Camera model: intrinsics from fovy, distortion remap tables, exposure, blur, read noise.
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/sensors/camera_model.hpp"

namespace sim {
namespace {

// These tests are about the simple model (the realistic one: physical_camera_test.cpp).
CameraSpec spec1280() {
  CameraSpec c;
  c.model = CameraSpec::Model::Simple;
  c.read_noise = 0.0;
  return c;
}

TEST(CameraModel, IntrinsicsFollowFovyAndPixelCentres) {
  const CameraModel cam(spec1280());
  const double fy = 512.0 / std::tan(20.0 * M_PI / 180.0);  // 1406.7 px
  EXPECT_NEAR(cam.K()(1, 1), fy, 1e-9);
  EXPECT_NEAR(cam.K()(0, 0), fy, 1e-9);  // square pixels
  EXPECT_DOUBLE_EQ(cam.K()(0, 2), 639.5);
  EXPECT_DOUBLE_EQ(cam.K()(1, 2), 511.5);
  const tracker::CameraCalibration cal = cam.calibration();
  EXPECT_EQ(cal.width, 1280);
  EXPECT_EQ(cal.height, 1024);
  EXPECT_EQ(cal.K, cam.K());
}

TEST(CameraModel, CalibrationCarriesTheDistortion) {
  CameraSpec c = spec1280();
  c.distortion = {-0.15, 0.06, 0.001, -0.0005, 0.01};
  const CameraModel cam(c);
  EXPECT_TRUE(cam.hasDistortion());
  EXPECT_EQ(cam.calibration().dist, c.distortion);
}

TEST(CameraModel, RemapSourcesProjectBackOntoTheirPixels) {
  CameraSpec c = spec1280();
  c.distortion = {-0.15, 0.06, 0.0012, -0.0008, 0.0};
  const CameraModel cam(c);
  double worst = 0.0;
  for (int v = 0; v < 1024; v += 73) {
    for (int u = 0; u < 1280; u += 91) {
      const cv::Point2d src = cam.undistortedSource({double(u), double(v)});
      // Back through the pinhole to a ray, then forward through K and the distortion.
      const cv::Point3d ray((src.x - cam.K()(0, 2)) / cam.K()(0, 0),
                            (src.y - cam.K()(1, 2)) / cam.K()(1, 1), 1.0);
      const cv::Point2d back = cam.project({ray})[0];
      worst = std::max(worst, cv::norm(back - cv::Point2d(u, v)));
    }
  }
  std::printf("distortion remap round trip: worst %.2e px\n", worst);
  EXPECT_LT(worst, 1e-3);
}

TEST(CameraModel, DistortionMovesImageContentToTheDistortedProjection) {
  CameraSpec c = spec1280();
  c.distortion = {-0.2, 0.05, 0.0, 0.0, 0.0};
  const CameraModel cam(c);
  // A bright 5x5 square at an undistorted location far off-centre.
  cv::Mat ideal = cv::Mat::zeros(1024, 1280, CV_8UC3);
  const cv::Point2d ideal_centre(1100.0, 200.0);
  ideal(cv::Rect(1098, 198, 5, 5)).setTo(cv::Scalar::all(255));
  const cv::Mat distorted = cam.distort(ideal);
  cv::Mat gray;
  cv::extractChannel(distorted, gray, 0);
  const cv::Moments m = cv::moments(gray, false);
  const cv::Point2d found(m.m10 / m.m00, m.m01 / m.m00);
  const cv::Point3d ray((ideal_centre.x - 639.5) / cam.K()(0, 0),
                        (ideal_centre.y - 511.5) / cam.K()(1, 1), 1.0);
  const cv::Point2d expected = cam.project({ray})[0];
  std::printf("moved %.1f px, centroid error %.3f px\n", cv::norm(expected - ideal_centre),
              cv::norm(found - expected));
  EXPECT_GT(cv::norm(expected - ideal_centre), 10.0);  // barrel distortion pulls it inwards
  EXPECT_LT(cv::norm(found - expected), 0.3);
}

TEST(CameraModel, ExposureAndGainScaleAndSaturate) {
  CameraSpec c = spec1280();
  c.width = 64, c.height = 32;
  c.exposure_ms = 4.0;
  c.gain = 1.5;  // scale 3
  const CameraModel cam(c);
  EXPECT_DOUBLE_EQ(cam.brightnessScale(), 3.0);
  cv::Mat frame(32, 64, CV_8UC3, cv::Scalar(20, 50, 200));
  std::mt19937_64 rng(3);
  const cv::Mat out = cam.expose(frame, rng);
  EXPECT_EQ(out.at<cv::Vec3b>(5, 5), cv::Vec3b(60, 150, 255));  // 600 clips at 255
}

TEST(CameraModel, SubframesSpanTheExposureAndAverage) {
  CameraSpec c = spec1280();
  c.width = 32, c.height = 16;
  c.exposure_ms = 4.0;
  c.blur_subframes = 4;
  const CameraModel cam(c);
  const std::vector<double> t = cam.subframeTimes(1.0);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_NEAR(t[0], 0.9985, 1e-12);
  EXPECT_NEAR(t[3], 1.0015, 1e-12);
  EXPECT_NEAR(t[1] - t[0], 0.001, 1e-12);
  std::vector<cv::Mat> frames = {cv::Mat(16, 32, CV_8UC3, cv::Scalar::all(0)),
                                 cv::Mat(16, 32, CV_8UC3, cv::Scalar::all(100)),
                                 cv::Mat(16, 32, CV_8UC3, cv::Scalar::all(200)),
                                 cv::Mat(16, 32, CV_8UC3, cv::Scalar::all(40))};
  c.exposure_ms = 2.0;  // unit brightness
  std::mt19937_64 rng(3);
  const cv::Mat out = CameraModel(c).expose(frames, rng);
  EXPECT_EQ(out.at<cv::Vec3b>(3, 3), cv::Vec3b(85, 85, 85));
}

TEST(CameraModel, ReadNoiseHasTheConfiguredStdAndFollowsTheSeed) {
  CameraSpec c = spec1280();
  c.width = 256, c.height = 256;
  c.read_noise = 2.0;
  const CameraModel cam(c);
  const cv::Mat grey(256, 256, CV_8UC3, cv::Scalar::all(100));
  std::mt19937_64 a(42), b(42), other(43);
  const cv::Mat first = cam.expose(grey, a), again = cam.expose(grey, b),
                different = cam.expose(grey, other);
  cv::Mat diff;
  first.convertTo(diff, CV_64F);
  diff -= cv::Scalar::all(100);
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff.reshape(1), mean, stddev);
  std::printf("read noise: mean %.3f DN, std %.3f DN (configured 2.0)\n", mean[0], stddev[0]);
  EXPECT_NEAR(stddev[0], 2.0 * std::sqrt(1.0 + 1.0 / (12 * 4.0)), 0.05);  // plus rounding
  EXPECT_NEAR(mean[0], 0.0, 0.03);
  EXPECT_EQ(cv::norm(first, again, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(first, different, cv::NORM_INF), 0.0);
}

TEST(CameraModel, BadSpecsAreClearErrors) {
  CameraSpec c = spec1280();
  c.exposure_ms = 0.0;
  try {
    CameraModel cam(c);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "camera: exposure_ms must be > 0, got 0");
  }
  c = spec1280();
  c.blur_subframes = 0;
  EXPECT_THROW(CameraModel{c}, std::invalid_argument);
  const CameraModel ok(spec1280());
  std::mt19937_64 rng(1);
  EXPECT_THROW(ok.expose(cv::Mat(10, 10, CV_8UC3), rng), std::invalid_argument);
}

}  // namespace
}  // namespace sim
