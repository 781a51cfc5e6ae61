#include "sim/plant/gimbal_firmware.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

GimbalFirmware::GimbalFirmware(const GimbalFirmwareParams& params) : params_(params) {}

void GimbalFirmware::receive(const tracker::AimCommand& command) {
  command_ = command;
  offsets_ready_ = false;
}

void GimbalFirmware::hold(double yaw, double pitch) {
  command_.reset();
  hold_yaw_ = yaw;
  hold_pitch_ = pitch;
}

std::optional<GimbalFirmware::Sample> GimbalFirmware::ownAt(double t) const {
  if (history_.empty()) return std::nullopt;
  if (t <= history_.front().t) return history_.front();
  if (t >= history_.back().t) return history_.back();
  // Ticks are uniform, so a binary search over the deque is exact and cheap.
  auto it = std::lower_bound(history_.begin(), history_.end(), t,
                             [](const Sample& s, double time) { return s.t < time; });
  const Sample& b = *it;
  const Sample& a = *(it - 1);
  const double w = (t - a.t) / (b.t - a.t);
  return Sample{t, a.yaw + w * (b.yaw - a.yaw), a.pitch + w * (b.pitch - a.pitch)};
}

double GimbalFirmware::yawSetpoint(double t) const {
  if (!command_ || !offsets_ready_) return hold_yaw_;
  return command_->yaw_target + yaw_offset_ +
         command_->yaw_rate_ff * (t - command_->t_ref_ns * 1e-9);
}

double GimbalFirmware::pitchSetpoint(double t) const {
  if (!command_ || !offsets_ready_) return hold_pitch_;
  const double sp = command_->pitch_target + pitch_offset_ +
                    command_->pitch_rate_ff * (t - command_->t_ref_ns * 1e-9);
  return std::clamp(sp, params_.pitch_min, params_.pitch_max);
}

double GimbalFirmware::axisTorque(const AxisGains& g, Axis& axis, double setpoint, double rate_ff,
                                  const AxisState& s, double dt) {
  const double rate_sp = g.kp_position * (setpoint - s.angle) + rate_ff;
  const double rate_error = rate_sp - s.rate;
  const double unclamped = g.kp_velocity * rate_error + g.ki_velocity * axis.integral;
  // Integrate only while not saturated (anti-windup).
  if (std::abs(unclamped) < g.torque_limit) axis.integral += rate_error * dt;
  return std::clamp(g.kp_velocity * rate_error + g.ki_velocity * axis.integral, -g.torque_limit,
                    g.torque_limit);
}

GimbalTorques GimbalFirmware::tick(double t, const AxisState& yaw, const AxisState& pitch) {
  const double dt = history_.empty() ? 0.0 : t - last_t_;
  last_t_ = t;
  history_.push_back({t, yaw.angle, pitch.angle});
  while (history_.size() > 2 && history_.front().t < t - params_.history_s) history_.pop_front();

  if (command_ && !offsets_ready_) {
    const auto own = ownAt(command_->t_ref_ns * 1e-9);
    yaw_offset_ = own->yaw - command_->yaw_est;
    pitch_offset_ = own->pitch - command_->pitch_est;
    offsets_ready_ = true;
  }
  const bool commanded = command_.has_value();
  const double yaw_ff = commanded ? command_->yaw_rate_ff : 0.0;
  const double pitch_ff = commanded ? command_->pitch_rate_ff : 0.0;
  GimbalTorques out;
  out.yaw = axisTorque(params_.yaw, yaw_axis_, yawSetpoint(t), yaw_ff, yaw, dt);
  out.pitch = axisTorque(params_.pitch, pitch_axis_, pitchSetpoint(t), pitch_ff, pitch, dt);
  return out;
}

}  // namespace sim
