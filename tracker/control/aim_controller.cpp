#include "tracker/control/aim_controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tracker/core/angles.hpp"

namespace tracker {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("AimParams: ") + what);
}

}  // namespace

double facingAngle(const Eigen::Vector3d& plate_position, double plate_yaw) {
  return std::abs(wrapToPi(plate_yaw - std::atan2(-plate_position.y(), -plate_position.x())));
}

AimController::AimController(const AimParams& p, const BallisticsParams& ballistics)
    : params_(p), ballistics_(ballistics) {
  require(p.compute_latency >= 0.0 && p.command_latency >= 0.0 && p.shot_delay >= 0.0,
          "latencies must be >= 0 s");
  require(p.feedforward_dt > 0.0, "feedforward_dt must be > 0 s");
  require(p.switch_hysteresis >= 0.0, "switch_hysteresis must be >= 0 rad");
  require(p.max_facing_angle > 0.0 && p.max_facing_angle <= kPi / 2,
          "max_facing_angle must be in (0, pi/2] rad");
  require(p.fire_margin >= 0.0, "fire_margin must be >= 0 m");
  require(p.small_plate_width > 0.0 && p.small_plate_height > 0.0 && p.large_plate_width > 0.0 &&
              p.large_plate_height > 0.0,
          "plate sizes must be > 0 m");
  require(p.max_flight_time_iterations >= 1, "max_flight_time_iterations must be >= 1");
  require(p.flight_time_tolerance > 0.0, "flight_time_tolerance must be > 0 s");
}

int AimController::chooseArmor(const std::vector<PredictedArmor>& armors) const {
  // Plates whose facing is unknown count as facing us; among equals the first wins.
  auto facing = [](const PredictedArmor& a) {
    return a.yaw_known ? facingAngle(a.position, a.yaw) : 0.0;
  };
  int best = 0;
  for (int i = 1; i < static_cast<int>(armors.size()); ++i)
    if (facing(armors[i]) < facing(armors[best])) best = i;
  // Hysteresis: keep the previous plate unless another faces us clearly better.
  for (int i = 0; i < static_cast<int>(armors.size()); ++i) {
    if (armors[i].id == last_armor_id_ &&
        facing(armors[i]) <= facing(armors[best]) + params_.switch_hysteresis)
      return i;
  }
  return best;
}

AimController::Shot AimController::solveShot(const TargetModel& target, double t_shot, int armor_id,
                                             const Shot* warm_start) const {
  Shot shot;
  double flight_time = warm_start
                           ? warm_start->solution.flight_time
                           : target.centerAt(t_shot).norm() / ballistics_.params().muzzle_speed;
  const BallisticSolution* warm = warm_start ? &warm_start->solution : nullptr;
  for (int i = 0; i < params_.max_flight_time_iterations; ++i) {
    const double t_hit = t_shot + flight_time;
    const std::vector<PredictedArmor> armors = target.armorsAt(t_hit);
    int index = -1;
    if (armor_id < 0) {
      if (!armors.empty()) index = chooseArmor(armors);
    } else {
      for (int k = 0; k < static_cast<int>(armors.size()); ++k)
        if (armors[k].id == armor_id) index = k;
    }
    if (index < 0) {
      shot.found = false;
      shot.solution.status = BallisticStatus::InvalidTarget;
      return shot;
    }
    shot.armor = armors[index];
    shot.solution = ballistics_.solve(shot.armor.position, warm);
    shot.impact_time = t_hit;
    if (!shot.solution.ok()) {
      shot.found = false;
      return shot;
    }
    shot.found = true;
    warm = &shot.solution;
    const bool settled =
        std::abs(shot.solution.flight_time - flight_time) < params_.flight_time_tolerance;
    flight_time = shot.solution.flight_time;
    if (settled) break;
  }
  return shot;
}

bool AimController::insideWindow(double lateral, double vertical, double facing_angle,
                                 ArmorType type) const {
  const bool small = type == ArmorType::Small;
  // A plate turned by the facing angle looks narrower by its cosine.
  const double half_width = 0.5 * (small ? params_.small_plate_width : params_.large_plate_width) *
                            std::cos(facing_angle);
  const double half_height =
      0.5 * (small ? params_.small_plate_height : params_.large_plate_height);
  return std::abs(lateral) < half_width - params_.fire_margin &&
         std::abs(vertical) < half_height - params_.fire_margin;
}

AimResult AimController::compute(const TargetModel& target, double t_now,
                                 const BarrelState& barrel) {
  AimResult r;
  const double t_shot = t_now + params_.compute_latency + params_.command_latency;
  const Shot shot = solveShot(target, t_shot, -1, last_shot_.found ? &last_shot_ : nullptr);
  r.ballistic_status = shot.solution.status;
  last_shot_ = shot;
  if (!shot.found) return r;
  last_armor_id_ = shot.armor.id;

  const BallisticSolution& sol = shot.solution;
  r.valid = true;
  r.armor_id = shot.armor.id;
  r.aim_point = shot.armor.position;
  r.flight_time = sol.flight_time;
  r.impact_time = shot.impact_time;
  r.facing_angle = shot.armor.yaw_known ? facingAngle(shot.armor.position, shot.armor.yaw) : 0.0;
  r.yaw = barrel.yaw + wrapToPi(sol.yaw - barrel.yaw);
  r.pitch = sol.pitch;

  // Feed-forward: the same plate, one step later.
  const Shot next = solveShot(target, t_shot + params_.feedforward_dt, shot.armor.id, &shot);
  if (next.found) {
    r.yaw_rate_ff = wrapToPi(next.solution.yaw - sol.yaw) / params_.feedforward_dt;
    r.pitch_rate_ff = (next.solution.pitch - sol.pitch) / params_.feedforward_dt;
  }

  // The projectile leaves shot_delay after the trigger: a barrel slewing through the plate has
  // turned past it by then, and the direction the shot needs has moved on with the target.
  // Both checks must pass: extrapolating a barrel that is still braking onto the plate would
  // fire too early.
  const Eigen::Vector3d to_plate = r.aim_point - sol.muzzle_position;
  const double across = std::hypot(to_plate.x(), to_plate.y());
  r.distance = to_plate.norm();
  r.lateral_error = wrapToPi(barrel.yaw - sol.yaw) * across;
  r.vertical_error = (barrel.pitch - sol.pitch) * r.distance;
  const double to_exit = t_shot - t_now + params_.shot_delay;
  r.exit_lateral_error =
      r.lateral_error + (barrel.yaw_rate * to_exit - r.yaw_rate_ff * params_.shot_delay) * across;
  r.exit_vertical_error =
      r.vertical_error +
      (barrel.pitch_rate * to_exit - r.pitch_rate_ff * params_.shot_delay) * r.distance;
  const ArmorType type = target.armorType();
  r.fire = r.facing_angle <= params_.max_facing_angle &&
           insideWindow(r.lateral_error, r.vertical_error, r.facing_angle, type) &&
           insideWindow(r.exit_lateral_error, r.exit_vertical_error, r.facing_angle, type);
  return r;
}

}  // namespace tracker
