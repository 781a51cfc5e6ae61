#include "sim/links/oracle_target.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace sim {

namespace {

Eigen::Matrix3d yawRotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Vector3d bodyOrigin(const PlanarState& s) { return {s.position.x(), s.position.y(), 0.0}; }

}  // namespace

OracleTarget::OracleTarget(const World& world, int robot)
    : motion_(world.robotMotion(robot)), type_(armorTypeOf(world.robotSpec(robot).type)) {
  const PlanarState now = world.robotState(robot);
  const Eigen::Matrix3d R_world_body = yawRotation(now.yaw);
  for (const ArmorPlateState& p : world.armorPlates()) {
    if (p.robot != robot) continue;
    local_centers_.push_back(R_world_body.transpose() * (p.center - bodyOrigin(now)));
    local_normals_.push_back(R_world_body.transpose() * p.normal);
  }
}

void OracleTarget::setFrame(const Eigen::Matrix3d& C_n_world, const Eigen::Vector3d& origin_world) {
  C_n_world_ = C_n_world;
  origin_world_ = origin_world;
}

void OracleTarget::platesAt(double t, std::vector<Eigen::Vector3d>& centers,
                            std::vector<Eigen::Vector3d>& normals) const {
  const PlanarState s = motion_.at(t);
  const Eigen::Matrix3d R = yawRotation(s.yaw);
  centers.clear();
  normals.clear();
  for (std::size_t i = 0; i < local_centers_.size(); ++i) {
    centers.push_back(bodyOrigin(s) + R * local_centers_[i]);
    normals.push_back(R * local_normals_[i]);
  }
}

std::vector<tracker::PredictedArmor> OracleTarget::armorsAt(double t) const {
  const PlanarState s = motion_.at(t);
  const Eigen::Matrix3d R = yawRotation(s.yaw);
  const Eigen::Vector3d omega(0.0, 0.0, s.yaw_rate);
  const Eigen::Vector3d v_body(s.velocity.x(), s.velocity.y(), 0.0);
  std::vector<tracker::PredictedArmor> out;
  for (std::size_t i = 0; i < local_centers_.size(); ++i) {
    const Eigen::Vector3d lever = R * local_centers_[i];
    const Eigen::Vector3d normal_n = C_n_world_ * (R * local_normals_[i]);
    tracker::PredictedArmor a;
    a.id = static_cast<int>(i);
    a.position = C_n_world_ * (bodyOrigin(s) + lever - origin_world_);
    a.velocity = C_n_world_ * (v_body + omega.cross(lever));
    a.yaw = std::atan2(normal_n.y(), normal_n.x());
    a.yaw_known = true;
    out.push_back(a);
  }
  return out;
}

Eigen::Vector3d OracleTarget::centerAt(double t) const {
  const PlanarState s = motion_.at(t);
  Eigen::Vector3d c = bodyOrigin(s);
  if (!local_centers_.empty()) c.z() = local_centers_.front().z();
  return C_n_world_ * (c - origin_world_);
}

}  // namespace sim
