// PnP on exact and noisy keypoints from known armor poses.
#include "tracker/perception/pnp_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "synthetic_armor.hpp"

namespace {

using synthetic::ArmorSpec;
using synthetic::kDegToRad;
using tracker::ArmorType;
using tracker::PnpMethod;
using tracker::PnpSolver;

ArmorSpec poseAt(double distance_m, double yaw_deg, ArmorType type, double lateral_m = 0.0) {
  ArmorSpec a;
  a.type = type;
  a.position_c = Eigen::Vector3d(lateral_m, -0.1, distance_m);
  a.R_c_armor = synthetic::armorRotation(yaw_deg * kDegToRad, 15 * kDegToRad);
  return a;
}

double rotationErrorDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() / kDegToRad;
}

// OpenCV 4.6's P3P is inexact on a rectangle's corners (three of them always form a right
// angle, opencv/opencv#4854); with the polishing in pnp_solver.cpp most, not all, poses
// come out right. Pinned here so that a change of OpenCV or of the mitigation shows.
TEST(PnpSolver, P3pIsRightOnMostExactKeypoints) {
  const auto cam = synthetic::testCamera();
  const PnpSolver solver(cam, PnpMethod::P3p);
  int cases = 0, right = 0;
  for (double d : {1.0, 3.0, 5.0, 8.0})
    for (double yaw : {-50.0, -20.0, 0.0, 25.0, 50.0})
      for (ArmorType type : {ArmorType::Small, ArmorType::Large}) {
        const ArmorSpec truth = poseAt(d, yaw, type, 0.1 * d);
        const auto pose = solver.solve(synthetic::groundTruthKeypoints(cam, truth), type);
        ++cases;
        right +=
            pose && (pose->position_c - truth.position_c).norm() < 1e-3 * truth.position_c.norm();
      }
  std::printf("  p3p: %d of %d exact-keypoint poses within 0.1%% of distance\n", right, cases);
  EXPECT_GE(right, cases * 3 / 4);
}

class PnpMethods : public ::testing::TestWithParam<PnpMethod> {};

TEST_P(PnpMethods, ExactKeypointsGivePositionWithinATenthOfAPercent) {
  auto cam = synthetic::testCamera();
  cam.dist = {-0.08, 0.05, 0.0005, -0.0003, 0.0};  // a real lens: solved through distortion
  const PnpSolver solver(cam, GetParam());
  double worst_rel = 0, worst_rot = 0;
  for (double d : {1.0, 3.0, 5.0, 8.0})
    for (double yaw : {-50.0, -20.0, 0.0, 25.0, 50.0})
      for (ArmorType type : {ArmorType::Small, ArmorType::Large}) {
        const ArmorSpec truth = poseAt(d, yaw, type, 0.1 * d);
        const auto pose = solver.solve(synthetic::groundTruthKeypoints(cam, truth), type);
        ASSERT_TRUE(pose.has_value()) << "d=" << d << " yaw=" << yaw;
        worst_rel = std::max(
            worst_rel, (pose->position_c - truth.position_c).norm() / truth.position_c.norm());
        worst_rot = std::max(worst_rot, rotationErrorDeg(pose->R_c_armor, truth.R_c_armor));
        EXPECT_LT(pose->reprojection_error_px, 0.01);
      }
  std::printf("  %s: worst position error %.2e of distance, worst rotation error %.3f deg\n",
              tracker::toString(GetParam()), worst_rel, worst_rot);
  EXPECT_LT(worst_rel, 1e-3);
  EXPECT_LT(worst_rot, 0.5);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, PnpMethods,
                         ::testing::Values(PnpMethod::Ippe, PnpMethod::Ap3p, PnpMethod::Iterative),
                         [](const ::testing::TestParamInfo<PnpMethod>& method) {
                           return std::string(tracker::toString(method.param));
                         });

// Depth noise model. Depth comes from the image size of the plate: the bar spacing d_px =
// f s cos(yaw) / z (from 4 x coordinates, std sigma_px each, so std sigma_px) and the bar
// length L = f l / z (4 y coordinates, std sigma_px). For a plate facing the camera the
// other pose parameters are, to first order, orthogonal to the scale, and the Fisher
// information on z is (f / z^2)^2 (s^2 + l^2) / sigma_px^2:
//   sigma_z = z^2 sigma_px c / (f s),  c = s / sqrt(s^2 + l^2)  (0.926 small, 0.973 large).
// Once the plate is yawed, d_px also moves with the yaw, which at 5 m is barely observable
// (perspective is weak), so the spacing's information goes to the yaw and only the bar
// length is left: c -> s / l (2.45 small, 4.18 large). The Cramer-Rao bound of the full
// 6-DOF problem (numeric Jacobian below) covers both cases and is what is asserted.
double closedFormDepthStd(double z, double sigma_px, double f, ArmorType type) {
  const auto& g = tracker::geometryOf(type);
  const double c = g.bar_spacing_m / std::hypot(g.bar_spacing_m, g.bar_length_m);
  return z * z * sigma_px * c / (f * g.bar_spacing_m);
}

// Pinhole projection in double precision (the test camera has no distortion).
Eigen::Matrix<double, 8, 1> projectedKeypoints(const synthetic::ArmorSpec& a) {
  const auto K = synthetic::testCamera().K;
  const auto model = tracker::armorModelPoints(a.type);
  Eigen::Matrix<double, 8, 1> v;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p =
        a.R_c_armor * Eigen::Vector3d(model[i].x, model[i].y, model[i].z) + a.position_c;
    v.segment<2>(2 * i) << K(0, 0) * p.x() / p.z() + K(0, 2), K(1, 1) * p.y() / p.z() + K(1, 2);
  }
  return v;
}

// sqrt of the (z, z) entry of sigma^2 (J^T J)^-1, J = d keypoints / d (t, small rotation).
double cramerRaoDepthStd(const synthetic::ArmorSpec& truth, double sigma_px) {
  Eigen::Matrix<double, 8, 6> J;
  const double h = 1e-6;
  for (int p = 0; p < 6; ++p) {
    synthetic::ArmorSpec plus = truth, minus = truth;
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();
    delta(p % 3) = h;
    if (p < 3) {
      plus.position_c += delta;
      minus.position_c -= delta;
    } else {
      plus.R_c_armor =
          Eigen::AngleAxisd(h, delta.normalized()).toRotationMatrix() * truth.R_c_armor;
      minus.R_c_armor =
          Eigen::AngleAxisd(-h, delta.normalized()).toRotationMatrix() * truth.R_c_armor;
    }
    J.col(p) = (projectedKeypoints(plus) - projectedKeypoints(minus)) / (2 * h);
  }
  const Eigen::Matrix<double, 6, 6> cov = sigma_px * sigma_px * (J.transpose() * J).inverse();
  return std::sqrt(cov(2, 2));
}

struct DepthStats {
  double mean_error = 0;
  double std = 0;
};

DepthStats monteCarloDepth(PnpMethod method, ArmorType type, double yaw_deg, int trials,
                           uint64_t seed) {
  const auto cam = synthetic::testCamera();
  const PnpSolver solver(cam, method);
  const ArmorSpec truth = poseAt(5.0, yaw_deg, type);
  const auto exact = synthetic::groundTruthKeypoints(cam, truth);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.5);
  double sum = 0, sum_sq = 0;
  int n = 0;
  for (int t = 0; t < trials; ++t) {
    auto k = exact;
    for (auto& p : k)
      p += cv::Point2f(static_cast<float>(noise(rng)), static_cast<float>(noise(rng)));
    const auto pose = solver.solve(k, type);
    if (!pose) continue;
    const double e = pose->position_c.z() - truth.position_c.z();
    sum += e;
    sum_sq += e * e;
    ++n;
  }
  EXPECT_EQ(n, trials);
  DepthStats s;
  s.mean_error = sum / n;
  s.std = std::sqrt(sum_sq / n - s.mean_error * s.mean_error);
  return s;
}

TEST(PnpSolver, DepthNoiseAtFiveMetresMatchesTheModel) {
  const double f = synthetic::testCamera().K(0, 0);
  for (ArmorType type : {ArmorType::Small, ArmorType::Large})
    for (double yaw : {0.0, 30.0}) {
      const DepthStats s = monteCarloDepth(PnpMethod::Ippe, type, yaw, 2000, 42);
      const double crb = cramerRaoDepthStd(poseAt(5.0, yaw, type), 0.5);
      std::printf(
          "  ippe %s yaw %2.0f: depth std %.4f m, bias %+.4f m; Cramer-Rao %.4f m (ratio %.2f)",
          tracker::toString(type), yaw, s.std, s.mean_error, crb, s.std / crb);
      if (yaw == 0.0) {
        const double closed = closedFormDepthStd(5.0, 0.5, f, type);
        std::printf("; closed form %.4f m (ratio %.2f)", closed, s.std / closed);
        // The closed form is the bound at yaw 0 up to the 15 deg pitch and off-axis position.
        EXPECT_NEAR(closed, crb, 0.1 * crb);
      }
      std::printf("\n");
      EXPECT_GE(s.std / crb, 0.5);
      EXPECT_LE(s.std / crb, 2.0);
    }
}

TEST(PnpSolver, OtherMethodsDepthNoiseIsNearTheBound) {
  const double crb = cramerRaoDepthStd(poseAt(5.0, 0.0, ArmorType::Small), 0.5);
  for (PnpMethod m : {PnpMethod::Ap3p, PnpMethod::Iterative}) {
    const DepthStats s = monteCarloDepth(m, ArmorType::Small, 0.0, 1000, 43);
    std::printf("  %s small yaw 0: depth std %.4f m (ratio to Cramer-Rao %.2f)\n",
                tracker::toString(m), s.std, s.std / crb);
    EXPECT_LE(s.std / crb, 2.5);  // AP3P solves from three points: somewhat above the bound
  }
}

TEST(PnpSolver, IppePicksThePhysicalOfItsTwoSolutions) {
  const auto cam = synthetic::testCamera();
  const PnpSolver solver(cam);
  for (double yaw : {-40.0, -15.0, 15.0, 40.0}) {
    const ArmorSpec truth = poseAt(2.0, yaw, ArmorType::Small);
    const auto pose = solver.solve(synthetic::groundTruthKeypoints(cam, truth), ArmorType::Small);
    ASSERT_TRUE(pose);
    EXPECT_LT(rotationErrorDeg(pose->R_c_armor, truth.R_c_armor), 0.1) << "yaw " << yaw;
  }
}

TEST(PnpSolver, ModelPointsFollowTheKeypointOrder) {
  const auto m = tracker::armorModelPoints(ArmorType::Small);
  EXPECT_DOUBLE_EQ(m[0].x, -0.0675);
  EXPECT_DOUBLE_EQ(m[0].y, -0.0275);
  EXPECT_DOUBLE_EQ(m[1].y, 0.0275);
  EXPECT_DOUBLE_EQ(m[2].x, 0.0675);
  EXPECT_DOUBLE_EQ(m[3].y, -0.0275);
  EXPECT_DOUBLE_EQ(tracker::armorModelPoints(ArmorType::Large)[2].x, 0.115);
}

TEST(PnpSolver, BadInputIsRejected) {
  auto cam = synthetic::testCamera();
  const PnpSolver solver(cam);
  std::array<cv::Point2f, 4> nan_points;
  nan_points.fill(cv::Point2f(std::nanf(""), 1.f));
  EXPECT_FALSE(solver.solve(nan_points, ArmorType::Small).has_value());
  std::array<cv::Point2f, 4> collapsed;
  collapsed.fill(cv::Point2f(640.f, 512.f));
  EXPECT_FALSE(solver.solve(collapsed, ArmorType::Small).has_value());
  cam.K(0, 0) = 0.0;
  EXPECT_THROW(PnpSolver{cam}, std::invalid_argument);
}

}  // namespace
