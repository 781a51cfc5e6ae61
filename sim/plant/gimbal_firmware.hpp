// The gimbal MCU at 1 kHz: keeps a history of its own angles, turns each aim command into a
// setpoint relative to that history (DESIGN.md: setpoint = own(t_ref) + (target - est)),
// and runs a cascade position -> velocity -> torque loop per axis.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include "sim/plant/gimbal_torques.hpp"
#include "tracker/core/types.hpp"

namespace sim {

struct AxisGains {
  double kp_position = 25.0;  // 1/s: angle error -> rate setpoint
  double kp_velocity = 0.6;   // N·m·s/rad
  double ki_velocity = 6.0;   // N·m/rad
  double torque_limit = 3.0;  // N·m
};

struct GimbalFirmwareParams {
  AxisGains yaw;
  AxisGains pitch{25.0, 0.4, 4.0, 2.0};
  double pitch_min = -0.35, pitch_max = 0.60;  // rad: setpoint clamp
  double history_s = 1.0;                      // own-angle history kept for t_ref lookups
};

// The firmware's own view of one axis at one tick: angle in its own reference, and rate.
struct AxisState {
  double angle = 0.0;
  double rate = 0.0;
};

class GimbalFirmware {
 public:
  explicit GimbalFirmware(const GimbalFirmwareParams& params);
  // A command delivered to the MCU now; takes effect at the next tick.
  void receive(const tracker::AimCommand& command);
  // Holds the given angles until a command arrives (open loop or before the first command).
  void hold(double yaw, double pitch);
  GimbalTorques tick(double t, const AxisState& yaw, const AxisState& pitch);
  double yawSetpoint(double t) const;
  double pitchSetpoint(double t) const;
  bool firing() const { return command_ && command_->fire; }

 private:
  struct Sample {
    double t, yaw, pitch;
  };
  struct Axis {
    double integral = 0.0;
  };
  std::optional<Sample> ownAt(double t) const;
  double axisTorque(const AxisGains& g, Axis& axis, double setpoint, double rate_ff,
                    const AxisState& s, double dt);

  GimbalFirmwareParams params_;
  std::deque<Sample> history_;
  std::optional<tracker::AimCommand> command_;
  double yaw_offset_ = 0.0, pitch_offset_ = 0.0;  // own(t_ref) - est, fixed per command
  double hold_yaw_ = 0.0, hold_pitch_ = 0.0;
  bool offsets_ready_ = false;
  Axis yaw_axis_, pitch_axis_;
  double last_t_ = 0.0;
};

}  // namespace sim
