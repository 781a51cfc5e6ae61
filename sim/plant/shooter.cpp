#include "sim/plant/shooter.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace sim {

Shooter::Shooter(const ShooterSpec& spec, uint64_t seed) : spec_(spec), rng_(seed) {}

void Shooter::tick(double t, bool fire) {
  if (!fire || spec_.max_rate <= 0.0) return;
  // A small epsilon keeps a 1 kHz tick from missing the exact period by rounding.
  if (t - last_trigger_ < 1.0 / spec_.max_rate - 1e-9) return;
  last_trigger_ = t;
  ++triggered_;
  std::normal_distribution<double> speed(spec_.speed, spec_.speed_std);
  std::normal_distribution<double> angle(0.0, spec_.dispersion_mrad * 1e-3);
  Shot s;
  s.t_exit = t + spec_.trigger_delay_ms * 1e-3;
  s.speed = speed(rng_);
  s.error_yaw = angle(rng_);
  s.error_pitch = angle(rng_);
  in_barrel_.push_back(s);
}

std::vector<Shot> Shooter::takeExited(double t) {
  std::vector<Shot> out;
  while (!in_barrel_.empty() && in_barrel_.front().t_exit <= t) {
    out.push_back(in_barrel_.front());
    in_barrel_.pop_front();
  }
  return out;
}

Eigen::Vector3d shotDirection(const Eigen::Matrix3d& barrel_axes, const Shot& shot) {
  // Positive pitch error turns the barrel up, which is a negative rotation about its left axis.
  const Eigen::Matrix3d error = (Eigen::AngleAxisd(shot.error_yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(-shot.error_pitch, Eigen::Vector3d::UnitY()))
                                    .toRotationMatrix();
  return (barrel_axes * error * Eigen::Vector3d::UnitX()).normalized();
}

}  // namespace sim
