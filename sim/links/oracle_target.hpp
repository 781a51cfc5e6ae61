// Ground truth as a TargetModel: the enemy's scripted motion, rested on the terrain, gives
// every armor's exact position at any time, so the aim stage can be measured against perfect
// knowledge. That knowledge includes the future (a waypoint's corner, a spin-rate change);
// predictFrom() limits it to the present, extrapolated at constant velocity and spin rate:
// the ceiling of a tracker whose estimate were exact.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sim/world/world.hpp"
#include "tracker/estimation/target_model.hpp"

namespace sim {

class OracleTarget : public tracker::TargetModel {
 public:
  // Plate layout of enemy robot `robot` (0: the first, 1: second_enemy) read from the world's
  // current state (fixed in that robot's body frame). The oracle tracker engages robot 0 only.
  explicit OracleTarget(const World& world, int robot = 0);

  // The n-frame of the query: world axes rotated by C_n_world, origin at `origin_world`.
  void setFrame(const Eigen::Matrix3d& C_n_world, const Eigen::Vector3d& origin_world);

  // Answers for any time from the robot's state at t_now alone (constant velocity, spin rate
  // and tilt), as an exact estimate with the tracker's motion model would.
  void predictFrom(double t_now) { present_ = t_now; }

  std::vector<tracker::PredictedArmor> armorsAt(double t) const override;
  Eigen::Vector3d centerAt(double t) const override;
  tracker::ArmorType armorType() const override { return type_; }

  // World-frame plate centres and outward normals at time t.
  void platesAt(double t, std::vector<Eigen::Vector3d>& centers,
                std::vector<Eigen::Vector3d>& normals) const;

 private:
  // The robot's pose at t: the script's, or extrapolated from the present once one is set.
  ChassisPose poseAt(double t) const;

  const World& world_;  // its robot's pose at any time (script on terrain)
  std::optional<double> present_;
  int robot_;
  tracker::ArmorType type_;
  std::vector<Eigen::Vector3d> local_centers_;  // enemy body frame
  std::vector<Eigen::Vector3d> local_normals_;
  Eigen::Matrix3d C_n_world_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin_world_ = Eigen::Vector3d::Zero();
};

}  // namespace sim
