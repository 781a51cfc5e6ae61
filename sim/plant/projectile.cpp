#include "sim/plant/projectile.hpp"

namespace sim {

namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

Eigen::Vector3d acceleration(const Eigen::Vector3d& v, double k) {
  return kGravity - k * v.norm() * v;
}

}  // namespace

ProjectileState stepProjectile(const ProjectileState& s, double k, double dt) {
  const Eigen::Vector3d& p = s.position;
  const Eigen::Vector3d& v = s.velocity;
  const Eigen::Vector3d k1v = acceleration(v, k), k1p = v;
  const Eigen::Vector3d k2v = acceleration(v + 0.5 * dt * k1v, k), k2p = v + 0.5 * dt * k1v;
  const Eigen::Vector3d k3v = acceleration(v + 0.5 * dt * k2v, k), k3p = v + 0.5 * dt * k2v;
  const Eigen::Vector3d k4v = acceleration(v + dt * k3v, k), k4p = v + dt * k3v;
  ProjectileState next;
  next.position = p + dt / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
  next.velocity = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  return next;
}

}  // namespace sim
