// How a wheeled chassis sits on the terrain: the floor height under its four wheel contacts
// (which turn with its yaw), a least-squares plane through them, and the body posed on that
// plane. Kinematic: the enemy is scripted, its wheels never leave the floor.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/world/motion.hpp"
#include "sim/world/terrain.hpp"

namespace sim {

// A robot body's pose and velocity in the world frame. The body frame's origin is on the
// floor under the robot's centre (robot_mjcf.hpp); its rotation is the yaw, then `tilt`.
struct ChassisPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m: body origin
  double yaw = 0.0;                                    // rad: the script's yaw
  // The chassis plane's tilt in the yawed frame: the shortest rotation taking z to the
  // plane's normal. Identity (`level`) where the wheels' heights fit a horizontal plane.
  Eigen::Quaterniond tilt = Eigen::Quaterniond::Identity();
  bool level = true;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s: of the body origin
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, world axes

  Eigen::Quaterniond orientation() const;  // body -> world
  Eigen::Matrix3d rotation() const;        // body -> world
  // World velocity of a point fixed to the body, at world position p.
  Eigen::Vector3d velocityAt(const Eigen::Vector3d& p) const;
};

// The chassis at planar state s on `terrain`, its wheel contacts at (+-length/2, +-width/2)
// in the body frame (`wheelbase` = length, width; length 0: two wheels on the y axis, the
// pitch held level as a balance robot holds it). Height and tilt follow the plane fit; the
// vertical velocity and tilt rate follow the wheels' motion over the terrain's slope.
ChassisPose restOn(const Terrain& terrain, const PlanarState& s, const Eigen::Vector2d& wheelbase);

}  // namespace sim
