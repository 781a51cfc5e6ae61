// One gimbal axis' drive when it is not rigid: the motor's rotor turns the load through a
// torsional spring and damper (belts, couplings, the structure's compliance) with a dead
// band (gear or linkage backlash) in series. The firmware senses the load (the IMU), so the
// play and the resonance sit inside its loop, as on a real gimbal.
#pragma once

namespace sim {

struct ElasticDriveParams {
  double rotor_inertia = 0.002;  // kg·m², the motor's rotor (and what turns with it)
  double stiffness = 0.0;        // N·m/rad, when the play is taken up
  double damping = 0.0;          // N·m·s/rad, when the play is taken up
  double backlash = 0.0;         // rad, total play (the rotor moves freely across it)
};

// The spring and damper of a drive whose rotor-minus-load deflection and its rate are given:
// no torque inside the play, a spring measured from the play's edge outside it.
double driveCouplingTorque(const ElasticDriveParams& p, double deflection, double deflection_rate);

// The stiffness and damping that give a two-inertia drive its first resonance (Hz) with the
// given damping ratio.
ElasticDriveParams driveForResonance(double rotor_inertia, double load_inertia, double resonance_hz,
                                     double damping_ratio, double backlash);

class ElasticDriveAxis {
 public:
  // The rotor starts at rest at the load's angle, centred in the play.
  ElasticDriveAxis(const ElasticDriveParams& params, double load_angle);

  // Advances the rotor by dt under the motor torque against the load (held at the given
  // angle and rate over dt) and returns the drive's mean torque on the load over dt.
  double step(double motor_torque, double load_angle, double load_rate, double dt);

  double rotorAngle() const { return angle_; }
  double rotorRate() const { return rate_; }

 private:
  ElasticDriveParams params_;
  double angle_, rate_ = 0.0;
};

}  // namespace sim
