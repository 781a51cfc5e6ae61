// Projectile flight: gravity plus quadratic drag, a = g - k |v| v, integrated with RK4.
#pragma once

#include <Eigen/Core>

namespace sim {

struct ProjectileState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s, world
};

ProjectileState stepProjectile(const ProjectileState& s, double drag_k, double dt);

}  // namespace sim
