#include "tracker/estimation/camera_extrinsics.hpp"

#include <cmath>
#include <stdexcept>

#include "tracker/core/angles.hpp"

namespace tracker {

CameraExtrinsicsParams cameraExtrinsicsFromDegrees(double mount_z_deg, double mount_x_deg,
                                                   double mount_y_deg,
                                                   const Eigen::Vector3d& t_cb_m) {
  CameraExtrinsicsParams p;
  p.mount_z_rad = mount_z_deg * kDegToRad;
  p.mount_x_rad = mount_x_deg * kDegToRad;
  p.mount_y_rad = mount_y_deg * kDegToRad;
  p.t_cb_m = t_cb_m;
  return p;
}

CameraExtrinsics::CameraExtrinsics(const CameraExtrinsicsParams& params)
    : C_cb_(nominalPermutation() *
            mountRotationZXY(params.mount_z_rad, params.mount_x_rad, params.mount_y_rad)),
      t_cb_(params.t_cb_m) {
  if (!C_cb_.allFinite() || !t_cb_.allFinite()) {
    throw std::invalid_argument("CameraExtrinsicsParams: angles and t_cb_m must be finite");
  }
}

Eigen::Matrix3d CameraExtrinsics::nominalPermutation() {
  // Columns are the c axes expressed in b: c.x = -b.y, c.y = -b.z, c.z = b.x.
  Eigen::Matrix3d P;
  // clang-format off
  P << 0.0, 0.0, 1.0,
      -1.0, 0.0, 0.0,
      0.0, -1.0, 0.0;
  // clang-format on
  return P;
}

Eigen::Matrix3d CameraExtrinsics::mountRotationZXY(double z_rad, double x_rad, double y_rad) {
  return (Eigen::AngleAxisd(z_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(x_rad, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(y_rad, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Eigen::Vector3d CameraExtrinsics::cameraToBody(const Eigen::Vector3d& r_c) const {
  return C_cb_ * r_c + t_cb_;
}

Eigen::Vector3d CameraExtrinsics::bodyToCamera(const Eigen::Vector3d& r_b) const {
  return C_cb_.transpose() * (r_b - t_cb_);
}

Eigen::Vector3d CameraExtrinsics::bodyToNav(const Eigen::Quaterniond& q_nb,
                                            const Eigen::Vector3d& r_b) {
  return q_nb * r_b;
}

Eigen::Vector3d CameraExtrinsics::cameraToNav(const Eigen::Quaterniond& q_nb,
                                              const Eigen::Vector3d& r_c) const {
  return bodyToNav(q_nb, cameraToBody(r_c));
}

std::optional<Eigen::Vector3d> CameraExtrinsics::cameraToNav(const PoseHistory& history,
                                                             int64_t t_camera_ns,
                                                             const Eigen::Vector3d& r_c) const {
  const auto q_nb = history.at(t_camera_ns);
  if (!q_nb) return std::nullopt;
  return cameraToNav(*q_nb, r_c);
}

}  // namespace tracker
