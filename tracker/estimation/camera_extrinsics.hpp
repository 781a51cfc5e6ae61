// Camera-to-gimbal extrinsics (seed eq. 8) and the frame chain c -> b -> n (eq. 9).
// C_c^b = P * M: P is the nominal axis permutation (c.z -> b.x, c.x -> -b.y, c.y -> -b.z),
// M a small mounting rotation in the camera's own axes, composed Z-X-Y:
// M = Rz(mount_z) * Rx(mount_x) * Ry(mount_y)
// (z: roll about the optical axis, x: tilt about image-right, y: pan about image-down).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "tracker/estimation/pose_history.hpp"

namespace tracker {

struct CameraExtrinsicsParams {
  double mount_z_rad = 0.0;
  double mount_x_rad = 0.0;
  double mount_y_rad = 0.0;
  Eigen::Vector3d t_cb_m = Eigen::Vector3d::Zero();  // camera origin in b, m
};

// Converts config angles given in degrees.
CameraExtrinsicsParams cameraExtrinsicsFromDegrees(double mount_z_deg, double mount_x_deg,
                                                   double mount_y_deg,
                                                   const Eigen::Vector3d& t_cb_m);

class CameraExtrinsics {
 public:
  explicit CameraExtrinsics(const CameraExtrinsicsParams& params = {});

  static Eigen::Matrix3d nominalPermutation();
  static Eigen::Matrix3d mountRotationZXY(double z_rad, double x_rad, double y_rad);

  const Eigen::Matrix3d& C_cb() const { return C_cb_; }
  const Eigen::Vector3d& t_cb() const { return t_cb_; }

  // r_b = C_c^b r_c + t_c^b (eq. 8) and its inverse.
  Eigen::Vector3d cameraToBody(const Eigen::Vector3d& r_c) const;
  Eigen::Vector3d bodyToCamera(const Eigen::Vector3d& r_b) const;
  // r_n = C_b^n r_b (eq. 9); q_nb maps b into n.
  static Eigen::Vector3d bodyToNav(const Eigen::Quaterniond& q_nb, const Eigen::Vector3d& r_b);
  Eigen::Vector3d cameraToNav(const Eigen::Quaterniond& q_nb, const Eigen::Vector3d& r_c) const;
  // Same, with the attitude looked up at the frame's camera-clock capture time; std::nullopt
  // when the history cannot answer that time.
  std::optional<Eigen::Vector3d> cameraToNav(const PoseHistory& history, int64_t t_camera_ns,
                                             const Eigen::Vector3d& r_c) const;

 private:
  Eigen::Matrix3d C_cb_;
  Eigen::Vector3d t_cb_;
};

}  // namespace tracker
