// What lies between the firmware's torque commands and the gimbal's joints on a real
// robot: the motor's torque ripple, an elastic drive with backlash (elastic_drive.hpp), the
// kick of each shot on the pitch axis, and the chassis' vibration (from driving and the
// friction wheels) shaking the gimbal, which the camera and the IMU on it both feel. All off
// by default (the ideal plant); seeded.
#pragma once

#include <cstdint>
#include <optional>
#include <random>

#include "sim/plant/elastic_drive.hpp"
#include "sim/plant/gimbal_torques.hpp"
#include "sim/world/scenario.hpp"

namespace sim {

class GimbalMechanics {
 public:
  GimbalMechanics(const MechanicsSpec& spec, uint64_t seed);

  // A projectile left the muzzle at time t: its recoil acts from now on.
  void shotFired(double t);

  // The torques the motors deliver for the commanded ones, at the given joint angles.
  GimbalTorques motorTorques(const GimbalTorques& commanded, double yaw_angle,
                             double pitch_angle) const;

  // The torques from outside the motors at time t, advancing the vibration by dt.
  GimbalTorques disturbance(double t, double dt);

  // With an elastic drive (MechanicsSpec::elasticDrive) the motors turn rotors, not the
  // joints: `attachDrives` sets the rotors up at the joints' angles for the loads' inertias
  // (kg·m²), and `driveTorques` turns the motors' torques (already limited) into the
  // drives' torques on the joints over the coming dt.
  void attachDrives(double yaw_load_inertia, double pitch_load_inertia, double yaw, double pitch);
  GimbalTorques driveTorques(const GimbalTorques& motor, double yaw, double yaw_rate, double pitch,
                             double pitch_rate, double dt);
  bool elasticDrive() const { return spec_.elasticDrive(); }

 private:
  double ripple(double angle) const;
  void stepVibration(double dt);

  MechanicsSpec spec_;
  std::mt19937_64 rng_;
  double recoil_from_ = -1.0, recoil_until_ = -1.0;     // s, the last shot's pulse
  double vibration_yaw_ = 0.0, vibration_pitch_ = 0.0;  // N·m, low-passed noise
  std::optional<ElasticDriveAxis> yaw_drive_, pitch_drive_;
};

}  // namespace sim
