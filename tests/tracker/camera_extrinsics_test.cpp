// Camera extrinsics and the c -> b -> n chain; measurement-noise propagation (eq. 16-21).
#include "tracker/estimation/camera_extrinsics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tracker/core/angles.hpp"
#include "tracker/estimation/measurement_noise.hpp"

namespace tracker {
namespace {

constexpr double kDeg = kDegToRad;

TEST(CameraExtrinsicsTest, NominalPermutationMapsCameraAxesToBody) {
  const CameraExtrinsics extrinsics;  // no mounting error, no translation
  EXPECT_TRUE(extrinsics.cameraToBody(Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(
      extrinsics.cameraToBody(Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(
      extrinsics.cameraToBody(Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(extrinsics.C_cb().determinant(), 1.0, 1e-15);  // a rotation, not a reflection
}

TEST(CameraExtrinsicsTest, MountRotationIsZxyInCameraAxes) {
  // A pure pan of +2 deg about the camera's y (image-down) axis turns the optical axis
  // towards image-right (+x_c), i.e. towards -y_b.
  const CameraExtrinsics extrinsics(
      cameraExtrinsicsFromDegrees(0.0, 0.0, 2.0, Eigen::Vector3d::Zero()));
  const Eigen::Vector3d axis_b = extrinsics.cameraToBody(Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(axis_b.x(), std::cos(2.0 * kDeg), 1e-12);
  EXPECT_NEAR(axis_b.y(), -std::sin(2.0 * kDeg), 1e-12);
  EXPECT_NEAR(axis_b.z(), 0.0, 1e-12);
  const Eigen::Matrix3d expected =
      Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix() *
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_TRUE(CameraExtrinsics::mountRotationZXY(0.1, 0.2, 0.3).isApprox(expected, 1e-14));
}

TEST(CameraExtrinsicsTest, KnownPointRoundTrips) {
  const CameraExtrinsics extrinsics(
      cameraExtrinsicsFromDegrees(0.5, -0.8, 1.2, Eigen::Vector3d(0.08, 0.0, 0.05)));
  const Eigen::Vector3d r_c(0.3, -0.1, 5.0);
  const Eigen::Vector3d r_b = extrinsics.cameraToBody(r_c);
  // Nominally 5 m ahead, 0.3 m to the right (-y_b), 0.1 m up (+z_b), plus the offset.
  EXPECT_NEAR(r_b.x(), 5.0 + 0.08, 0.15);
  EXPECT_NEAR(r_b.y(), -0.3, 0.15);
  EXPECT_NEAR(r_b.z(), 0.1 + 0.05, 0.15);
  EXPECT_LT((extrinsics.bodyToCamera(r_b) - r_c).norm(), 1e-12);
}

TEST(CameraExtrinsicsTest, CameraToNavUsesTheAttitudeAtCaptureTime) {
  const CameraExtrinsics extrinsics(
      cameraExtrinsicsFromDegrees(0, 0, 0, Eigen::Vector3d(0.1, 0, 0)));
  PoseHistoryParams params;
  params.camera_clock_offset_ns = 1'000'000;
  PoseHistory history(params);
  // The gimbal yaws at 1 rad/s about n.z.
  for (int k = 0; k <= 100; ++k) {
    history.push(k * 1'000'000,
                 Eigen::Quaterniond(Eigen::AngleAxisd(1e-3 * k, Eigen::Vector3d::UnitZ())));
  }
  const Eigen::Vector3d r_c(0.0, 0.0, 4.9);  // 4.9 m along the optical axis -> 5 m along b.x
  const auto r_n = extrinsics.cameraToNav(history, 51'000'000, r_c);  // IMU time 50 ms
  ASSERT_TRUE(r_n.has_value());
  EXPECT_LT((*r_n - 5.0 * Eigen::Vector3d(std::cos(0.05), std::sin(0.05), 0.0)).norm(), 1e-12);
  EXPECT_FALSE(extrinsics.cameraToNav(history, 200'000'000, r_c).has_value());
}

TEST(MeasurementNoiseTest, JacobianMatchesFiniteDifferences) {
  const Eigen::Vector3d r_c(0.7, -0.4, 6.0);
  const double z = r_c.z(), alpha = std::atan(r_c.x() / z), beta = std::atan(r_c.y() / z);
  auto g = [](double zc, double a, double b) {
    return Eigen::Vector3d(zc * std::tan(a), zc * std::tan(b), zc);
  };
  const double h = 1e-6;
  Eigen::Matrix3d numeric;
  numeric.col(0) = (g(z + h, alpha, beta) - g(z - h, alpha, beta)) / (2 * h);
  numeric.col(1) = (g(z, alpha + h, beta) - g(z, alpha - h, beta)) / (2 * h);
  numeric.col(2) = (g(z, alpha, beta + h) - g(z, alpha, beta - h)) / (2 * h);
  EXPECT_LT((polarJacobian(r_c) - numeric).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(MeasurementNoiseTest, CameraCovarianceMatchesMonteCarloOfRawNoise) {
  // Draw [z, alpha, beta] with the raw noise, map through g, compare sample covariance.
  const MeasurementNoiseParams params;
  const Eigen::Vector3d r_c(0.5, 0.2, 5.0);
  const Eigen::Matrix3d R_r = rawMeasurementCovariance(r_c.z(), params);
  EXPECT_NEAR(std::sqrt(R_r(0, 0)), 0.003 * 25.0, 1e-15);  // sigma_z = k_z z^2
  std::mt19937_64 rng(4);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double alpha = std::atan(r_c.x() / r_c.z()), beta = std::atan(r_c.y() / r_c.z());
  const int n = 200'000;
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    const double zc = r_c.z() + std::sqrt(R_r(0, 0)) * unit(rng);
    const double a = alpha + std::sqrt(R_r(1, 1)) * unit(rng);
    const double b = beta + std::sqrt(R_r(2, 2)) * unit(rng);
    const Eigen::Vector3d d = Eigen::Vector3d(zc * std::tan(a), zc * std::tan(b), zc) - r_c;
    sum += d * d.transpose();
  }
  const Eigen::Matrix3d sample = sum / n;
  const Eigen::Matrix3d R_c = cameraCovariance(r_c, params);
  // Sample covariance relative error ~ sqrt(2/n) = 0.3 %; allow 2 % of the largest entry
  // per entry (normalised by the diagonal).
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(sample(i, j), R_c(i, j), 0.02 * std::sqrt(R_c(i, i) * R_c(j, j)))
          << i << "," << j;
    }
  }
}

TEST(MeasurementNoiseTest, FrameChainRotatesTheCovariance) {
  const MeasurementNoiseParams params;
  const Eigen::Vector3d r_c(0.0, 0.0, 4.0);  // on the optical axis: depth noise along c.z only
  const Eigen::Matrix3d C_cb = CameraExtrinsics::nominalPermutation();
  const Eigen::Quaterniond q_nb(
      Eigen::AngleAxisd(0.5 * 3.14159265358979323846, Eigen::Vector3d::UnitZ()));
  const Eigen::Matrix3d R_n = measurementCovarianceNav(r_c, C_cb, q_nb, params);
  // c.z -> b.x -> (yaw 90 deg) n.y: the large depth variance must land on n.y.
  const double depth_var = std::pow(0.003 * 16.0, 2);
  EXPECT_NEAR(R_n(1, 1), depth_var, 1e-12);
  const double angle_var = std::pow(4.0 * 3.6e-4, 2);
  EXPECT_NEAR(R_n(0, 0), angle_var, 1e-15);
  EXPECT_NEAR(R_n(2, 2), angle_var, 1e-15);
  EXPECT_TRUE(R_n.isApprox(R_n.transpose()));
}

TEST(MeasurementNoiseTest, RejectsPointsBehindTheCamera) {
  EXPECT_THROW(cameraCovariance(Eigen::Vector3d(0, 0, 0), MeasurementNoiseParams{}),
               std::invalid_argument);
  EXPECT_THROW(cameraCovariance(Eigen::Vector3d(0, 0, -2), MeasurementNoiseParams{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace tracker
