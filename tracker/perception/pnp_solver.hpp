// Armor pose from its four light-bar end points (seed section 2.3).
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <optional>

#include "tracker/core/types.hpp"

namespace tracker {

// IPPE suits four coplanar points (default); P3P (the seed's choice) and AP3P use
// exactly four points (three solve, the fourth picks among the solutions; OpenCV's P3P
// is inexact on a rectangle's corners, so its best pose is polished by LM, see
// pnp_solver.cpp); ITERATIVE is Levenberg-Marquardt from OpenCV's own initial guess.
enum class PnpMethod { Ippe, P3p, Ap3p, Iterative };

const char* toString(PnpMethod m);

struct ArmorPose {
  Eigen::Vector3d position_c = Eigen::Vector3d::Zero();     // plate centre, m, camera frame
  Eigen::Matrix3d R_c_armor = Eigen::Matrix3d::Identity();  // armor frame -> camera frame
  double reprojection_error_px = 0.0;                       // RMS over the 4 points
};

// Model points of an armor in its own frame (x right, y down, z into the plate), in the
// keypoint order of ArmorDetection: TL(-s/2,-l/2), BL(-s/2,l/2), BR(s/2,l/2), TR(s/2,-l/2).
std::array<cv::Point3d, 4> armorModelPoints(ArmorType type);

class PnpSolver {
 public:
  explicit PnpSolver(CameraCalibration calibration, PnpMethod method = PnpMethod::Ippe);

  // Pose of the plate whose keypoints were detected; nullopt when the solver fails or
  // the solution is not in front of the camera.
  std::optional<ArmorPose> solve(const ArmorDetection& armor) const;
  std::optional<ArmorPose> solve(const std::array<cv::Point2f, 4>& keypoints, ArmorType type) const;

  PnpMethod method() const { return method_; }
  const CameraCalibration& calibration() const { return calibration_; }

 private:
  CameraCalibration calibration_;
  PnpMethod method_;
  cv::Mat K_;
  cv::Mat dist_;
};

}  // namespace tracker
