#include "sim/links/oracle_target.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace sim {

namespace {

Eigen::Matrix3d yawRotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// Body -> world; on a level floor exactly the planar yaw rotation.
Eigen::Matrix3d bodyRotation(const ChassisPose& pose) {
  const Eigen::Matrix3d R = yawRotation(pose.yaw);
  return pose.level ? R : Eigen::Matrix3d(R * pose.tilt.toRotationMatrix());
}

}  // namespace

OracleTarget::OracleTarget(const World& world, int robot)
    : world_(world), robot_(robot), type_(armorTypeOf(world.robotSpec(robot).type)) {
  const ChassisPose now = world.robotPoseAt(robot, world.time());
  const Eigen::Matrix3d R_world_body = bodyRotation(now);
  for (const ArmorPlateState& p : world.armorPlates()) {
    if (p.robot != robot) continue;
    local_centers_.push_back(R_world_body.transpose() * (p.center - now.position));
    local_normals_.push_back(R_world_body.transpose() * p.normal);
  }
}

ChassisPose OracleTarget::poseAt(double t) const {
  if (!present_) return world_.robotPoseAt(robot_, t);
  ChassisPose p = world_.robotPoseAt(robot_, *present_);
  const double dt = t - *present_;
  p.position += p.velocity * dt;
  p.yaw += p.angular_velocity.z() * dt;
  return p;
}

void OracleTarget::setFrame(const Eigen::Matrix3d& C_n_world, const Eigen::Vector3d& origin_world) {
  C_n_world_ = C_n_world;
  origin_world_ = origin_world;
}

void OracleTarget::platesAt(double t, std::vector<Eigen::Vector3d>& centers,
                            std::vector<Eigen::Vector3d>& normals) const {
  const ChassisPose s = poseAt(t);
  const Eigen::Matrix3d R = bodyRotation(s);
  centers.clear();
  normals.clear();
  for (std::size_t i = 0; i < local_centers_.size(); ++i) {
    centers.push_back(s.position + R * local_centers_[i]);
    normals.push_back(R * local_normals_[i]);
  }
}

std::vector<tracker::PredictedArmor> OracleTarget::armorsAt(double t) const {
  const ChassisPose s = poseAt(t);
  const Eigen::Matrix3d R = bodyRotation(s);
  std::vector<tracker::PredictedArmor> out;
  for (std::size_t i = 0; i < local_centers_.size(); ++i) {
    const Eigen::Vector3d lever = R * local_centers_[i];
    const Eigen::Vector3d normal_n = C_n_world_ * (R * local_normals_[i]);
    tracker::PredictedArmor a;
    a.id = static_cast<int>(i);
    a.position = C_n_world_ * (s.position + lever - origin_world_);
    a.velocity = C_n_world_ * (s.velocity + s.angular_velocity.cross(lever));
    a.yaw = std::atan2(normal_n.y(), normal_n.x());
    a.yaw_known = true;
    out.push_back(a);
  }
  return out;
}

// The body's axis at the first plate's height (on a level floor: straight above its origin).
Eigen::Vector3d OracleTarget::centerAt(double t) const {
  const ChassisPose s = poseAt(t);
  Eigen::Vector3d c = s.position;
  if (!local_centers_.empty()) {
    const Eigen::Vector3d up(0.0, 0.0, local_centers_.front().z());
    if (s.level)
      c.z() += up.z();
    else
      c += bodyRotation(s) * up;
  }
  return C_n_world_ * (c - origin_world_);
}

}  // namespace sim
