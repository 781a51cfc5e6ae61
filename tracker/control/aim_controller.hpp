// Aim and fire control: from a TargetModel to gimbal yaw/pitch targets, feed-forward rates
// and a fire decision. The target is predicted to the moment the projectile arrives
// (now + compute and command latency + flight time, iterated), the armor that
// will face us best then is chosen (with hysteresis), and ballistics turns the plate's
// predicted position into angles.
#pragma once

#include <Eigen/Core>

#include "tracker/control/ballistics.hpp"
#include "tracker/estimation/target_model.hpp"

namespace tracker {

struct AimParams {
  double compute_latency = 0.002;     // s, frame in hand to command sent (detect, solve, aim)
  double command_latency = 0.002;     // s, command sent to the gimbal/shooter acting on it
  double shot_delay = 0.010;          // s, shooter's trigger to the projectile leaving the muzzle
  double feedforward_dt = 0.01;       // s, finite-difference step of the feed-forward rates
  double switch_hysteresis = 0.17;    // rad, a new armor must face us this much better
  double max_facing_angle = 0.785;    // rad (45 deg): no fire at plates turned further away
  double fire_margin = 0.02;          // m, kept inside each plate edge
  double small_plate_width = 0.140;   // m, hittable plate size (DESIGN.md: ~140 x 125 mm)
  double small_plate_height = 0.125;  // m
  double large_plate_width = 0.230;   // m
  double large_plate_height = 0.127;  // m
  int max_flight_time_iterations = 10;
  double flight_time_tolerance = 1e-5;  // s
};

struct AimResult {
  bool valid = false;  // false: no armor or no ballistic solution (then fire is false)
  BallisticStatus ballistic_status = BallisticStatus::InvalidTarget;
  // n-frame angles of the barrel. yaw = atan2 of the aim direction, shifted by a multiple of
  // 2*pi to lie within pi of the gimbal yaw passed in, so (target - estimate) is the short way.
  double yaw = 0.0, pitch = 0.0;                  // rad
  double yaw_rate_ff = 0.0, pitch_rate_ff = 0.0;  // rad/s
  bool fire = false;
  // Diagnostics.
  int armor_id = -1;                                    // chosen plate
  Eigen::Vector3d aim_point = Eigen::Vector3d::Zero();  // plate centre at impact, n-frame
  double flight_time = 0.0;                             // s, muzzle to plate
  double impact_time = 0.0;                             // s, tracker time base
  double facing_angle = 0.0;  // rad, plate normal vs direction to us, at impact
  double distance = 0.0;      // m, muzzle to aim point
  // m, at the plate: where the barrel points now misses the direction the shot needs.
  double lateral_error = 0.0, vertical_error = 0.0;
  // m, the same when the shot leaves (now + latencies + shot_delay), the barrel turning on at
  // its present rate and the needed direction at the feed-forward rates.
  double exit_lateral_error = 0.0, exit_vertical_error = 0.0;
};

// The barrel's n-frame angles and how fast they change.
struct BarrelState {
  double yaw = 0.0, pitch = 0.0;            // rad
  double yaw_rate = 0.0, pitch_rate = 0.0;  // rad/s
};

class AimController {
 public:
  // Throws std::invalid_argument on bad params.
  explicit AimController(const AimParams& params = {}, const BallisticsParams& ballistics = {});

  // t_now: when the frame the target model was updated with is in hand (its delivery, s);
  // the command leaves compute_latency later. barrel: the tracker's estimate of the gimbal
  // now. It fires when the barrel is on the plate now and will still be when the shot leaves,
  // shot_delay after the trigger.
  AimResult compute(const TargetModel& target, double t_now, const BarrelState& barrel);
  // The same for a barrel standing still at these angles.
  AimResult compute(const TargetModel& target, double t_now, double gimbal_yaw,
                    double gimbal_pitch) {
    return compute(target, t_now, BarrelState{gimbal_yaw, gimbal_pitch, 0.0, 0.0});
  }
  // Forgets the chosen armor (call when the target changes or the estimator re-initialises).
  void reset() {
    last_armor_id_ = -1;
    last_shot_ = Shot{};
  }

  const Ballistics& ballistics() const { return ballistics_; }
  const AimParams& params() const { return params_; }

 private:
  struct Shot {
    bool found = false;
    PredictedArmor armor;
    BallisticSolution solution;
    double impact_time = 0.0;
  };
  // Iterates flight time until the plate predicted at impact is where the shot goes.
  // armor_id < 0: choose the best-facing armor at each iteration; otherwise keep that one.
  Shot solveShot(const TargetModel& target, double t_shot, int armor_id,
                 const Shot* warm_start) const;
  int chooseArmor(const std::vector<PredictedArmor>& armors) const;
  // Whether a shot missing the plate centre by these (m) is inside the fire window.
  bool insideWindow(double lateral, double vertical, double facing_angle, ArmorType type) const;

  AimParams params_;
  Ballistics ballistics_;
  int last_armor_id_ = -1;
  Shot last_shot_;  // previous frame's shot: only a warm start for the iterations
};

// Angle between a plate's outward normal (heading `yaw`) and the direction from the plate to
// the n-frame origin (our gimbal pivot), in [0, pi].
double facingAngle(const Eigen::Vector3d& plate_position, double plate_yaw);

}  // namespace tracker
