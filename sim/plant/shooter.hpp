// The shooter's firmware: fire requests, rate limit, trigger-to-muzzle delay, and the
// seeded spread of each projectile's speed and direction.
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "sim/world/scenario.hpp"

namespace sim {

// A projectile leaving the muzzle: speed and a small direction error in the barrel frame.
struct Shot {
  double t_exit = 0.0;       // s
  double speed = 0.0;        // m/s
  double error_yaw = 0.0;    // rad, about the barrel's up axis
  double error_pitch = 0.0;  // rad, about the barrel's left axis
};

class Shooter {
 public:
  Shooter(const ShooterSpec& spec, uint64_t seed);
  // Called every firmware tick with the latest fire flag.
  void tick(double t, bool fire);
  // Shots whose trigger delay has elapsed by time t, in order.
  std::vector<Shot> takeExited(double t);
  int triggered() const { return triggered_; }

 private:
  ShooterSpec spec_;
  std::mt19937_64 rng_;
  double last_trigger_ = -1e9;
  int triggered_ = 0;
  std::deque<Shot> in_barrel_;
};

// Unit direction of a shot given the barrel's world-frame axes (x forward, y left, z up).
Eigen::Vector3d shotDirection(const Eigen::Matrix3d& barrel_axes, const Shot& shot);

}  // namespace sim
