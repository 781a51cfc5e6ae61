// Projectile ballistics: gravity plus quadratic drag, integrated numerically (RK4), and
// the inverse problem "which yaw/pitch puts the projectile through a point in the n-frame".
#pragma once

#include <Eigen/Core>

namespace tracker {

struct BallisticsParams {
  double muzzle_speed = 23.0;       // m/s, along the barrel
  double drag_coefficient = 0.019;  // 1/m: drag acceleration = -k |v| v (17 mm projectile)
  double gravity = 9.81;            // m/s^2, along -z of the n-frame
  // Muzzle position relative to the gimbal pivot, b-frame (x along the barrel, y left, z up).
  Eigen::Vector3d muzzle_offset_b{0.15, 0.0, 0.0};
  double integration_step = 2e-2;  // s, fixed RK4 step (misses by 9 um at 5, 20 or 40 ms)
  double max_range = 20.0;         // m, horizontal distance from the muzzle
  double max_flight_time = 3.0;    // s
  double min_pitch = -0.7;         // rad, gimbal limits (pitch positive up)
  double max_pitch = 0.7;          // rad
  double height_tolerance = 1e-5;  // m, height error at the target's range that counts as a hit
  int max_iterations = 60;         // per pitch search
};

enum class BallisticStatus {
  Ok,
  InvalidTarget,  // not finite, or (almost) straight above/below the muzzle
  OutOfRange,     // beyond max_range or max_flight_time
  TooSteep,       // the pitch it needs lies outside [min_pitch, max_pitch]
  NotConverged,   // the iteration did not settle (should not happen for sane params)
};
const char* toString(BallisticStatus s);

struct BallisticSolution {
  BallisticStatus status = BallisticStatus::InvalidTarget;
  double yaw = 0.0;          // rad, n-frame: heading of the barrel, atan2(d_y, d_x)
  double pitch = 0.0;        // rad, positive up
  double flight_time = 0.0;  // s, muzzle to target
  Eigen::Vector3d muzzle_position = Eigen::Vector3d::Zero();  // n-frame, at the solution
  bool ok() const { return status == BallisticStatus::Ok; }
};

struct ProjectileState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, n-frame
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s
};

class Ballistics {
 public:
  // Throws std::invalid_argument on non-physical params.
  explicit Ballistics(const BallisticsParams& params = {});

  // Yaw, pitch and flight time that put the projectile through `target_n` (n-frame, m),
  // low arc. `warm_start` (an earlier, nearby solution) only speeds the search up.
  BallisticSolution solve(const Eigen::Vector3d& target_n,
                          const BallisticSolution* warm_start = nullptr) const;

  // Unit barrel direction in the n-frame for gimbal angles yaw/pitch.
  static Eigen::Vector3d barrelDirection(double yaw, double pitch);
  Eigen::Vector3d muzzlePosition(double yaw, double pitch) const;
  // Projectile just leaving the muzzle.
  ProjectileState launchState(double yaw, double pitch) const;
  // Integrates the drag model for `duration` (s) with fixed RK4 steps.
  ProjectileState propagate(const ProjectileState& start, double duration) const;

  const BallisticsParams& params() const { return params_; }

 private:
  struct PitchSolution {
    double pitch = 0.0;
    double flight_time = 0.0;
  };
  struct RangeCrossing {
    bool reached = false;  // false: did not get to the range within max_flight_time
    double height = 0.0;
    double time = 0.0;
  };
  // Height and time at which a shot at `pitch` from the origin reaches horizontal distance
  // `range` (the trajectory is planar: drag is along the velocity, gravity vertical).
  RangeCrossing crossRange(double pitch, double range) const;
  BallisticStatus solvePitch(double range, double height, double pitch_guess,
                             PitchSolution& out) const;
  bool secantSearch(double range, double height, double pitch_guess, PitchSolution& out) const;
  BallisticStatus bracketSearch(double range, double height, PitchSolution& out) const;

  BallisticsParams params_;
};

}  // namespace tracker
