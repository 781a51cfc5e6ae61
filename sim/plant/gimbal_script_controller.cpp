#include "sim/plant/gimbal_script_controller.hpp"

#include <cmath>
#include <stdexcept>

namespace sim {

GimbalScriptController::GimbalScriptController(const GimbalSpec& spec,
                                               const GimbalScriptGains& gains)
    : spec_(spec), gains_(gains) {
  if (spec.sweep_yaw_amplitude != 0.0 && !(spec.sweep_period > 0.0)) {
    throw std::invalid_argument("gimbal.sweep_period must be > 0 when sweep_yaw_amplitude is set");
  }
}

double GimbalScriptController::yawReference(double t) const {
  if (spec_.sweep_yaw_amplitude == 0.0) return spec_.yaw;
  return spec_.yaw + spec_.sweep_yaw_amplitude * std::sin(2.0 * M_PI * t / spec_.sweep_period);
}

double GimbalScriptController::yawRateReference(double t) const {
  if (spec_.sweep_yaw_amplitude == 0.0) return 0.0;
  const double w = 2.0 * M_PI / spec_.sweep_period;
  return spec_.sweep_yaw_amplitude * w * std::cos(w * t);
}

GimbalTorques GimbalScriptController::torque(double t, double yaw, double yaw_rate, double pitch,
                                             double pitch_rate) const {
  GimbalTorques out;
  out.yaw =
      gains_.yaw_kp * (yawReference(t) - yaw) + gains_.yaw_kd * (yawRateReference(t) - yaw_rate);
  out.pitch = gains_.pitch_kp * (pitchReference() - pitch) - gains_.pitch_kd * pitch_rate;
  return out;
}

}  // namespace sim
