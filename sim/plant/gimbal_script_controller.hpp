// Open-loop gimbal script (no tracker in the loop): hold the GimbalSpec angles, optionally
// sweeping yaw sinusoidally, with a plain PD loop on the joint angles.
#pragma once

#include "sim/plant/gimbal_torques.hpp"
#include "sim/world/scenario.hpp"

namespace sim {

struct GimbalScriptGains {
  double yaw_kp = 30.0;  // N·m/rad
  double yaw_kd = 1.5;   // N·m·s/rad
  double pitch_kp = 20.0;
  double pitch_kd = 1.0;
};

class GimbalScriptController {
 public:
  explicit GimbalScriptController(const GimbalSpec& spec, const GimbalScriptGains& gains = {});
  // Reference angles and rates at time t: yaw = yaw0 + A sin(2 pi t / T), pitch held.
  double yawReference(double t) const;
  double yawRateReference(double t) const;
  double pitchReference() const { return spec_.pitch; }
  // Torques (unclamped; World::setGimbalTorque clamps) from the measured joint state.
  GimbalTorques torque(double t, double yaw, double yaw_rate, double pitch,
                       double pitch_rate) const;

 private:
  GimbalSpec spec_;
  GimbalScriptGains gains_;
};

}  // namespace sim
