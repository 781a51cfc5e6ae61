#include "sim/plant/elastic_drive.hpp"

#include <cmath>

namespace sim {

namespace {
// Rotor sub-steps per physics step: the rotor's own mode (stiffness on the rotor alone) is
// far faster than the load's, and explicit integration needs it resolved.
constexpr int kSubsteps = 20;
}  // namespace

double driveCouplingTorque(const ElasticDriveParams& p, double deflection, double deflection_rate) {
  const double half_play = 0.5 * p.backlash;
  if (std::abs(deflection) <= half_play) return 0.0;
  const double engaged = deflection - std::copysign(half_play, deflection);
  return p.stiffness * engaged + p.damping * deflection_rate;
}

ElasticDriveParams driveForResonance(double rotor_inertia, double load_inertia, double resonance_hz,
                                     double damping_ratio, double backlash) {
  // Two inertias on a spring: omega^2 = k / J_eff with J_eff = J_rotor J_load / (J_rotor + J_load).
  const double j_eff = rotor_inertia * load_inertia / (rotor_inertia + load_inertia);
  const double omega = 2.0 * M_PI * resonance_hz;
  ElasticDriveParams p;
  p.rotor_inertia = rotor_inertia;
  p.stiffness = omega * omega * j_eff;
  p.damping = 2.0 * damping_ratio * std::sqrt(p.stiffness * j_eff);
  p.backlash = backlash;
  return p;
}

ElasticDriveAxis::ElasticDriveAxis(const ElasticDriveParams& params, double load_angle)
    : params_(params), angle_(load_angle) {}

double ElasticDriveAxis::step(double motor_torque, double load_angle, double load_rate, double dt) {
  const double h = dt / kSubsteps;
  double load = load_angle, torque_sum = 0.0;
  for (int i = 0; i < kSubsteps; ++i) {
    const double coupling = driveCouplingTorque(params_, angle_ - load, rate_ - load_rate);
    // Semi-implicit Euler: rate first, then the angle with the new rate.
    rate_ += h * (motor_torque - coupling) / params_.rotor_inertia;
    angle_ += h * rate_;
    load += h * load_rate;
    torque_sum += coupling;
  }
  return torque_sum / kSubsteps;
}

}  // namespace sim
