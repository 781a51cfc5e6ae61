// The field's floor height: flat at z = 0 but for the scenario's ramps and bumps
// (RampSpec, BumpSpec in scenario.hpp). The enemy's chassis rests on it (chassis_rest.hpp);
// the MJCF draws the same profiles (robot_mjcf.cpp).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/world/scenario.hpp"

namespace sim {

class Terrain {
 public:
  Terrain() = default;
  Terrain(std::vector<RampSpec> ramps, std::vector<BumpSpec> bumps);

  bool flat() const { return ramps_.empty() && bumps_.empty(); }
  // Floor height at world (x, y), m. Where features overlap, the highest surface counts.
  double height(const Eigen::Vector2d& p) const;
  // dh/dx, dh/dy there (the highest feature's; zero on the floor, and taken as the
  // one-sided value on a kink or step).
  Eigen::Vector2d gradient(const Eigen::Vector2d& p) const;

 private:
  struct Sample {
    double height = 0.0;
    Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  };
  Sample sample(const Eigen::Vector2d& p) const;

  std::vector<RampSpec> ramps_;
  std::vector<BumpSpec> bumps_;
};

// A ramp's or bump's own profile at world p (zero off its footprint).
double rampHeight(const RampSpec& r, const Eigen::Vector2d& p);
double bumpHeight(const BumpSpec& b, const Eigen::Vector2d& p);

}  // namespace sim
