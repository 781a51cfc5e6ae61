#include "sim/plant/gimbal_mechanics.hpp"

#include <cmath>

namespace sim {

GimbalMechanics::GimbalMechanics(const MechanicsSpec& spec, uint64_t seed)
    : spec_(spec), rng_(seed) {}

void GimbalMechanics::shotFired(double t) {
  if (spec_.recoil_impulse <= 0.0) return;
  recoil_from_ = t;
  recoil_until_ = t + spec_.recoil_duration_ms * 1e-3;
}

double GimbalMechanics::ripple(double angle) const {
  return 1.0 + spec_.torque_ripple * std::sin(spec_.ripple_cycles_per_rev * angle);
}

void GimbalMechanics::stepVibration(double dt) {
  // First-order low-pass of white noise with corner vibration_hz, scaled so that its
  // steady-state std is vibration_torque: x += a (w - x), Var = a / (2 - a) Var(w).
  const double a = 1.0 - std::exp(-2.0 * M_PI * spec_.vibration_hz * dt);
  const double white_std = spec_.vibration_torque * std::sqrt((2.0 - a) / a);
  std::normal_distribution<double> white(0.0, white_std);
  vibration_yaw_ += a * (white(rng_) - vibration_yaw_);
  vibration_pitch_ += a * (white(rng_) - vibration_pitch_);
}

GimbalTorques GimbalMechanics::motorTorques(const GimbalTorques& commanded, double yaw_angle,
                                            double pitch_angle) const {
  return {commanded.yaw * ripple(yaw_angle), commanded.pitch * ripple(pitch_angle)};
}

GimbalTorques GimbalMechanics::disturbance(double t, double dt) {
  GimbalTorques out;
  // Recoil lifts the barrel: a rectangular pulse whose integral is the impulse.
  if (t >= recoil_from_ && t < recoil_until_ - 1e-9)
    out.pitch += spec_.recoil_impulse / (spec_.recoil_duration_ms * 1e-3);
  if (spec_.vibration_torque > 0.0) {
    stepVibration(dt);
    out.yaw += vibration_yaw_;
    out.pitch += vibration_pitch_;
  }
  return out;
}

void GimbalMechanics::attachDrives(double yaw_load_inertia, double pitch_load_inertia, double yaw,
                                   double pitch) {
  const double backlash = spec_.backlash_mrad * 1e-3;
  const auto drive = [&](double rotor, double load) {
    return driveForResonance(rotor, load, spec_.drive_resonance_hz, spec_.drive_damping_ratio,
                             backlash);
  };
  yaw_drive_.emplace(drive(spec_.rotor_inertia.x(), yaw_load_inertia), yaw);
  pitch_drive_.emplace(drive(spec_.rotor_inertia.y(), pitch_load_inertia), pitch);
}

GimbalTorques GimbalMechanics::driveTorques(const GimbalTorques& motor, double yaw, double yaw_rate,
                                            double pitch, double pitch_rate, double dt) {
  return {yaw_drive_->step(motor.yaw, yaw, yaw_rate, dt),
          pitch_drive_->step(motor.pitch, pitch, pitch_rate, dt)};
}

}  // namespace sim
