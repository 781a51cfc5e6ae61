// Motor torques for the gimbal's two joints, whoever drives them (firmware or script).
#pragma once

namespace sim {

struct GimbalTorques {
  double yaw = 0.0;    // N·m
  double pitch = 0.0;  // N·m
};

}  // namespace sim
