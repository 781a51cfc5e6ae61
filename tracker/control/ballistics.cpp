#include "tracker/control/ballistics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tracker/core/angles.hpp"

namespace tracker {
namespace {

constexpr double kAngleConvergence = 1e-10;  // rad, outer yaw/pitch fixed point
constexpr int kMaxOuterIterations = 30;
constexpr double kMinHorizontalRange = 1e-6;  // m: below this the yaw is undefined

// Planar projectile state in the vertical plane of the shot: [s, z, v_s, v_z].
using PlanarState = Eigen::Vector4d;

PlanarState planarDerivative(const PlanarState& x, double k, double g) {
  const double speed = std::hypot(x[2], x[3]);
  return PlanarState(x[2], x[3], -k * speed * x[2], -g - k * speed * x[3]);
}

PlanarState planarRk4(const PlanarState& x, double h, double k, double g) {
  const PlanarState k1 = planarDerivative(x, k, g);
  const PlanarState k2 = planarDerivative(x + 0.5 * h * k1, k, g);
  const PlanarState k3 = planarDerivative(x + 0.5 * h * k2, k, g);
  const PlanarState k4 = planarDerivative(x + h * k3, k, g);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

Eigen::Vector3d acceleration(const Eigen::Vector3d& v, double k, double g) {
  return Eigen::Vector3d(0.0, 0.0, -g) - k * v.norm() * v;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("BallisticsParams: " + what);
}

}  // namespace

const char* toString(BallisticStatus s) {
  switch (s) {
    case BallisticStatus::Ok:
      return "ok";
    case BallisticStatus::InvalidTarget:
      return "invalid_target";
    case BallisticStatus::OutOfRange:
      return "out_of_range";
    case BallisticStatus::TooSteep:
      return "too_steep";
    case BallisticStatus::NotConverged:
      return "not_converged";
  }
  return "?";
}

Ballistics::Ballistics(const BallisticsParams& p) : params_(p) {
  require(std::isfinite(p.muzzle_speed) && p.muzzle_speed > 0.0, "muzzle_speed must be > 0 m/s");
  require(std::isfinite(p.drag_coefficient) && p.drag_coefficient >= 0.0,
          "drag_coefficient must be >= 0 (1/m)");
  require(std::isfinite(p.gravity) && p.gravity >= 0.0, "gravity must be >= 0 m/s^2");
  require(p.muzzle_offset_b.allFinite(), "muzzle_offset_b must be finite");
  require(p.integration_step > 0.0 && p.integration_step <= 0.05,
          "integration_step must be in (0, 0.05] s");
  require(p.max_range > 0.0, "max_range must be > 0 m");
  require(p.max_flight_time > 0.0, "max_flight_time must be > 0 s");
  require(p.min_pitch > -kPi / 2 && p.max_pitch < kPi / 2 && p.min_pitch < p.max_pitch,
          "need -pi/2 < min_pitch < max_pitch < pi/2");
  require(p.height_tolerance > 0.0, "height_tolerance must be > 0 m");
  require(p.max_iterations >= 1, "max_iterations must be >= 1");
}

Eigen::Vector3d Ballistics::barrelDirection(double yaw, double pitch) {
  return Eigen::Vector3d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                         std::sin(pitch));
}

Eigen::Vector3d Ballistics::muzzlePosition(double yaw, double pitch) const {
  // b = Rz(yaw) * Ry(-pitch): pitching up turns the barrel (b.x) towards +z.
  const Eigen::Matrix3d c_bn = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()))
                                   .toRotationMatrix();
  return c_bn * params_.muzzle_offset_b;
}

ProjectileState Ballistics::launchState(double yaw, double pitch) const {
  return {muzzlePosition(yaw, pitch), params_.muzzle_speed * barrelDirection(yaw, pitch)};
}

ProjectileState Ballistics::propagate(const ProjectileState& start, double duration) const {
  if (!(duration > 0.0)) return start;
  const int steps = static_cast<int>(std::ceil(duration / params_.integration_step));
  const double h = duration / steps;
  const double k = params_.drag_coefficient, g = params_.gravity;
  ProjectileState x = start;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector3d p = x.position, v = x.velocity;
    const Eigen::Vector3d a1 = acceleration(v, k, g);
    const Eigen::Vector3d v2 = v + 0.5 * h * a1, a2 = acceleration(v2, k, g);
    const Eigen::Vector3d v3 = v + 0.5 * h * a2, a3 = acceleration(v3, k, g);
    const Eigen::Vector3d v4 = v + h * a3, a4 = acceleration(v4, k, g);
    x.position = p + (h / 6.0) * (v + 2.0 * v2 + 2.0 * v3 + v4);
    x.velocity = v + (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  }
  return x;
}

Ballistics::RangeCrossing Ballistics::crossRange(double pitch, double range) const {
  const double k = params_.drag_coefficient, g = params_.gravity, dt = params_.integration_step;
  PlanarState x(0.0, 0.0, params_.muzzle_speed * std::cos(pitch),
                params_.muzzle_speed * std::sin(pitch));
  double t = 0.0;
  while (t < params_.max_flight_time) {
    const double h = std::min(dt, params_.max_flight_time - t);
    const PlanarState next = planarRk4(x, h, k, g);
    if (next[0] >= range) {
      // Regula falsi on a partial RK4 step: s(tau) is nearly linear, so this settles at once.
      double tau_lo = 0.0, tau_hi = h, s_lo = x[0] - range, s_hi = next[0] - range;
      PlanarState at = next;
      double tau = h;
      for (int i = 0; i < 6 && s_hi - s_lo > 0.0; ++i) {
        tau = tau_lo - s_lo * (tau_hi - tau_lo) / (s_hi - s_lo);
        at = planarRk4(x, tau, k, g);
        const double s = at[0] - range;
        if (std::abs(s) < 1e-12) break;
        if (s < 0.0) {
          tau_lo = tau;
          s_lo = s;
        } else {
          tau_hi = tau;
          s_hi = s;
        }
      }
      return {true, at[1], t + tau};
    }
    x = next;
    t += h;
  }
  return {};
}

bool Ballistics::secantSearch(double range, double height, double pitch_guess,
                              PitchSolution& out) const {
  constexpr int kSecantIterations = 8;
  const double slack = 0.05;  // rad: let the secant wander a little past the limits
  double p0 = pitch_guess;
  double p1 = pitch_guess + (pitch_guess < params_.max_pitch ? 1e-3 : -1e-3);
  RangeCrossing c0 = crossRange(p0, range);
  if (!c0.reached) return false;
  double f0 = c0.height - height;
  if (std::abs(f0) < params_.height_tolerance) {
    out = {p0, c0.time};
    return p0 >= params_.min_pitch && p0 <= params_.max_pitch;
  }
  for (int i = 0; i < kSecantIterations; ++i) {
    const RangeCrossing c1 = crossRange(p1, range);
    if (!c1.reached) return false;
    const double f1 = c1.height - height;
    if (std::abs(f1) < params_.height_tolerance) {
      out = {p1, c1.time};
      return p1 >= params_.min_pitch && p1 <= params_.max_pitch;
    }
    if (f1 == f0) return false;
    const double p2 = p1 - f1 * (p1 - p0) / (f1 - f0);
    if (!(p2 > params_.min_pitch - slack && p2 < params_.max_pitch + slack)) return false;
    p0 = p1;
    f0 = f1;
    p1 = p2;
  }
  return false;
}

BallisticStatus Ballistics::bracketSearch(double range, double height, PitchSolution& out) const {
  // Height at the range grows with pitch on the low-arc branch: bracket it between the limits.
  auto height_error = [&](double pitch, RangeCrossing& c) {
    c = crossRange(pitch, range);
    return c.reached ? c.height - height : -1e9;  // not reaching the range counts as "too low"
  };
  RangeCrossing c_lo, c_hi;
  double lo = params_.min_pitch, hi = params_.max_pitch;
  double f_lo = height_error(lo, c_lo), f_hi = height_error(hi, c_hi);
  if (!c_hi.reached) return BallisticStatus::OutOfRange;
  if (f_hi < 0.0) return BallisticStatus::TooSteep;  // needs more than max_pitch (or more speed)
  if (c_lo.reached && f_lo > 0.0) return BallisticStatus::TooSteep;  // far below min_pitch
  bool lo_usable = c_lo.reached;
  int side = 0;  // Illinois: which end was kept last time
  for (int i = 0; i < params_.max_iterations; ++i) {
    double p = lo_usable ? (lo * f_hi - hi * f_lo) / (f_hi - f_lo) : 0.5 * (lo + hi);
    if (!(p > lo && p < hi)) p = 0.5 * (lo + hi);
    RangeCrossing c;
    const double f = height_error(p, c);
    if (c.reached && std::abs(f) < params_.height_tolerance) {
      out = {p, c.time};
      return BallisticStatus::Ok;
    }
    if (f < 0.0) {
      lo = p;
      f_lo = f;
      lo_usable = c.reached;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = p;
      f_hi = f;
      if (side == 1 && lo_usable) f_lo *= 0.5;
      side = 1;
    }
  }
  return BallisticStatus::NotConverged;
}

BallisticStatus Ballistics::solvePitch(double range, double height, double pitch_guess,
                                       PitchSolution& out) const {
  if (secantSearch(range, height, pitch_guess, out)) return BallisticStatus::Ok;
  return bracketSearch(range, height, out);
}

BallisticSolution Ballistics::solve(const Eigen::Vector3d& target_n,
                                    const BallisticSolution* warm_start) const {
  BallisticSolution sol;
  if (!target_n.allFinite()) return sol;  // InvalidTarget
  double yaw = std::atan2(target_n.y(), target_n.x());
  double pitch = 0.0;
  if (warm_start && warm_start->ok()) {
    yaw = warm_start->yaw;
    pitch = warm_start->pitch;
  } else {
    // Drag-free low-arc solution from the pivot as the first guess.
    const double r = std::hypot(target_n.x(), target_n.y()), h = target_n.z();
    const double v2 = params_.muzzle_speed * params_.muzzle_speed, g = params_.gravity;
    const double disc = v2 * v2 - g * (g * r * r + 2.0 * h * v2);
    pitch = (disc >= 0.0 && r > 0.0 && g > 0.0) ? std::atan((v2 - std::sqrt(disc)) / (g * r))
                                                : std::atan2(h, r);
    pitch = std::clamp(pitch, params_.min_pitch, params_.max_pitch);
  }
  for (int i = 0; i < kMaxOuterIterations; ++i) {
    // The shot's vertical plane must hold both the muzzle and the target: a fixed point,
    // because the muzzle itself moves with yaw and pitch.
    const Eigen::Vector3d d = target_n - muzzlePosition(yaw, pitch);
    const double range = std::hypot(d.x(), d.y());
    if (range < kMinHorizontalRange) {
      sol.status = BallisticStatus::InvalidTarget;
      return sol;
    }
    if (range > params_.max_range) {
      sol.status = BallisticStatus::OutOfRange;
      return sol;
    }
    const double new_yaw = std::atan2(d.y(), d.x());
    PitchSolution ps;
    sol.status = solvePitch(range, d.z(), pitch, ps);
    if (!sol.ok()) return sol;
    // Settled once the muzzle used for this pass moves less than a tenth of the tolerance.
    const double angle_change =
        std::max(std::abs(wrapToPi(new_yaw - yaw)), std::abs(ps.pitch - pitch));
    const bool settled =
        angle_change < kAngleConvergence ||
        angle_change * params_.muzzle_offset_b.norm() < 0.1 * params_.height_tolerance;
    yaw = new_yaw;
    pitch = ps.pitch;
    sol.flight_time = ps.flight_time;
    if (settled) {
      sol.yaw = yaw;
      sol.pitch = pitch;
      sol.muzzle_position = muzzlePosition(yaw, pitch);
      return sol;
    }
  }
  sol.status = BallisticStatus::NotConverged;
  return sol;
}

}  // namespace tracker
