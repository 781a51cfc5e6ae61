// Scripted planar motion: closed-form spin and translation profiles.
// Every profile is evaluated analytically (yaw is the exact integral of the yaw rate,
// velocity the exact derivative of position), so results do not depend on step size.
#include "sim/world/motion.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "sim/world/evasive_motion.hpp"

namespace sim {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Random spin rates are drawn for this much simulated time; past it the last rate holds.
constexpr double kRandomSpinHorizon = 600.0;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("ScriptedMotion: " + what);
}

void validateSpin(const SpinProfile& s) {
  require(std::isfinite(s.rate) && std::isfinite(s.amplitude),
          "spin rate/amplitude must be finite");
  using K = SpinProfile::Kind;
  if (s.kind == K::Sinusoidal || s.kind == K::Reversing)
    require(std::isfinite(s.period) && s.period > 0.0, "spin period must be > 0");
  if (s.kind == K::Random || s.kind == K::Evasive) {
    require(std::isfinite(s.hold) && s.hold > 0.0, "spin hold must be > 0");
    require(std::isfinite(s.min_rate) && std::isfinite(s.max_rate) && s.min_rate <= s.max_rate,
            "spin min_rate must be <= max_rate");
  }
  if (s.kind == K::Evasive)
    require(s.max_accel > 0.0 && s.max_jerk > 0.0 && s.reverse_probability >= 0.0 &&
                s.reverse_probability <= 1.0,
            "evasive spin needs max_accel, max_jerk > 0 and reverse_probability in [0, 1]");
}

void validateTranslation(const TranslationProfile& tr) {
  using K = TranslationProfile::Kind;
  if (tr.kind == K::Strafe) {
    require(std::isfinite(tr.period) && tr.period > 0.0, "strafe period must be > 0");
    require(tr.axis.allFinite() && tr.axis.norm() > 0.0, "strafe axis must be non-zero");
  }
  if (tr.kind == K::Waypoints)
    require(std::isfinite(tr.speed) && tr.speed > 0.0 && std::isfinite(tr.max_accel) &&
                tr.max_accel > 0.0,
            "waypoint speed and max_accel must be > 0");
  if (tr.kind == K::ConstantVelocity) require(tr.velocity.allFinite(), "velocity must be finite");
  if (tr.kind == K::Evasive)
    require(tr.speed > 0.0 && tr.amplitude > 0.0 && tr.hold > 0.0 && tr.max_accel > 0.0 &&
                tr.max_jerk > 0.0,
            "evasive translation needs speed, amplitude, hold, max_accel, max_jerk > 0");
}

// Distance covered and speed at time t (0 <= t <= legDuration) on a straight leg of `length`
// that starts and ends at rest: accelerating at `accel` to at most `speed`, cruising, then
// braking at `accel` (a trapezoidal speed profile, a triangle on a short leg).
struct LegProgress {
  double distance, speed;
};

double peakSpeedOf(double length, double speed, double accel) {
  return std::min(speed, std::sqrt(length * accel));
}

double legDuration(double length, double speed, double accel) {
  const double peak = peakSpeedOf(length, speed, accel);
  return 2.0 * peak / accel + (length - peak * peak / accel) / peak;
}

LegProgress alongLeg(double length, double speed, double accel, double t) {
  const double peak = peakSpeedOf(length, speed, accel);
  const double ramp_s = peak / accel, ramp_m = 0.5 * peak * ramp_s;
  const double cruise_s = (length - 2.0 * ramp_m) / peak;
  if (t < ramp_s) return {0.5 * accel * t * t, accel * t};
  if (t < ramp_s + cruise_s) return {ramp_m + peak * (t - ramp_s), peak};
  const double braking = std::min(t - ramp_s - cruise_s, ramp_s);
  return {length - ramp_m + peak * braking - 0.5 * accel * braking * braking,
          peak - accel * braking};
}

// Position and velocity at time t along a polyline whose every point is a stop: a robot
// reverses or turns sharply by braking to rest, at the wheels' grip limit `accel`.
void alongStops(const std::vector<Eigen::Vector2d>& pts, double t, double speed, double accel,
                Eigen::Vector2d& position, Eigen::Vector2d& velocity) {
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const Eigen::Vector2d leg = pts[i + 1] - pts[i];
    const double length = leg.norm();
    if (length <= 0.0) continue;  // repeated point: nothing to travel
    const double duration = legDuration(length, speed, accel);
    if (t < duration) {
      const LegProgress at = alongLeg(length, speed, accel, t);
      position = pts[i] + leg * (at.distance / length);
      velocity = leg * (at.speed / length);
      return;
    }
    t -= duration;
  }
  position = pts.back();  // reached the end: stand still
  velocity.setZero();
}

// The time one pass along a polyline of stops takes.
double stopsDuration(const std::vector<Eigen::Vector2d>& pts, double speed, double accel) {
  double total = 0.0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const double length = (pts[i + 1] - pts[i]).norm();
    if (length > 0.0) total += legDuration(length, speed, accel);
  }
  return total;
}

}  // namespace

ScriptedMotion::ScriptedMotion(const SpinProfile& spin, const TranslationProfile& translation,
                               Eigen::Vector2d start_position, double start_yaw, uint64_t seed)
    : spin_(spin), translation_(translation), start_(start_position), start_yaw_(start_yaw) {
  validateSpin(spin_);
  validateTranslation(translation_);
  require(start_.allFinite() && std::isfinite(start_yaw_), "start pose must be finite");
  if (translation_.kind == TranslationProfile::Kind::Strafe) translation_.axis.normalize();
  if (spin_.kind == SpinProfile::Kind::Random) {
    // Knot k holds the rate at t = k*hold; one knot past the horizon closes the last ramp.
    const size_t knots = static_cast<size_t>(std::ceil(kRandomSpinHorizon / spin_.hold)) + 2;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> draw(spin_.min_rate, spin_.max_rate);
    random_rates_.reserve(knots);
    for (size_t k = 0; k < knots; ++k)
      random_rates_.push_back(spin_.min_rate == spin_.max_rate ? spin_.min_rate : draw(rng));
  }
  if (spin_.kind == SpinProfile::Kind::Evasive) evasive_spin_ = evasiveSpin(spin_, seed);
  if (translation_.kind == TranslationProfile::Kind::Evasive)
    evasive_translation_ = evasiveTranslation(translation_, seed);
}

double ScriptedMotion::yawRateAt(double t) const {
  switch (spin_.kind) {
    case SpinProfile::Kind::Constant:
      return spin_.rate;
    case SpinProfile::Kind::Sinusoidal:
      return spin_.rate + spin_.amplitude * std::sin(kTwoPi * t / spin_.period);
    case SpinProfile::Kind::Reversing: {
      const double k = std::floor(t / spin_.period);
      return std::fmod(k, 2.0) == 0.0 ? spin_.rate : -spin_.rate;
    }
    case SpinProfile::Kind::Random: {
      const double u = t / spin_.hold;
      const size_t last = random_rates_.size() - 1;
      if (u >= static_cast<double>(last)) return random_rates_[last];
      const size_t k = static_cast<size_t>(u);
      const double f = u - static_cast<double>(k);
      return random_rates_[k] + (random_rates_[k + 1] - random_rates_[k]) * f;
    }
    case SpinProfile::Kind::Evasive:
      return evasive_spin_->value(t).x();
  }
  return 0.0;
}

double ScriptedMotion::yawAt(double t) const {
  switch (spin_.kind) {
    case SpinProfile::Kind::Constant:
      return start_yaw_ + spin_.rate * t;
    case SpinProfile::Kind::Sinusoidal: {
      const double w = kTwoPi / spin_.period;
      return start_yaw_ + spin_.rate * t + spin_.amplitude / w * (1.0 - std::cos(w * t));
    }
    case SpinProfile::Kind::Reversing: {
      // Triangle wave: after each pair of periods the net rotation is zero.
      const double k = std::floor(t / spin_.period);
      const double tau = t - k * spin_.period;
      const bool forward = std::fmod(k, 2.0) == 0.0;
      return forward ? start_yaw_ + spin_.rate * tau
                     : start_yaw_ + spin_.rate * (spin_.period - tau);
    }
    case SpinProfile::Kind::Random: {
      // Trapezoids over the whole ramps, then the partial ramp up to t.
      const double h = spin_.hold;
      const size_t last = random_rates_.size() - 1;
      const double u = t / h;
      const size_t full = u >= static_cast<double>(last) ? last : static_cast<size_t>(u);
      double yaw = start_yaw_;
      for (size_t k = 0; k < full; ++k) yaw += 0.5 * h * (random_rates_[k] + random_rates_[k + 1]);
      const double tau = t - static_cast<double>(full) * h;
      if (full == last) return yaw + random_rates_[last] * tau;
      return yaw + 0.5 * tau * (random_rates_[full] + yawRateAt(t));
    }
    case SpinProfile::Kind::Evasive:
      return start_yaw_ + evasive_spin_->integral(t).x();
  }
  return start_yaw_;
}

PlanarState ScriptedMotion::at(double t) const {
  require(std::isfinite(t) && t >= 0.0, "time must be finite and >= 0, got " + std::to_string(t));
  PlanarState s;
  s.yaw = yawAt(t);
  s.yaw_rate = yawRateAt(t);
  const TranslationProfile& tr = translation_;
  switch (tr.kind) {
    case TranslationProfile::Kind::Static:
      s.position = start_;
      break;
    case TranslationProfile::Kind::ConstantVelocity:
      s.position = start_ + tr.velocity * t;
      s.velocity = tr.velocity;
      break;
    case TranslationProfile::Kind::Strafe: {
      const double w = kTwoPi / tr.period;
      s.position = start_ + tr.axis * (tr.amplitude * std::sin(w * t));
      s.velocity = tr.axis * (tr.amplitude * w * std::cos(w * t));
      break;
    }
    case TranslationProfile::Kind::Waypoints: {
      std::vector<Eigen::Vector2d> pts;
      pts.reserve(tr.waypoints.size() + 2);
      pts.push_back(start_);
      pts.insert(pts.end(), tr.waypoints.begin(), tr.waypoints.end());
      if (tr.loop) pts.push_back(start_);
      const double lap = stopsDuration(pts, tr.speed, tr.max_accel);
      const double time = tr.loop && lap > 0.0 ? std::fmod(t, lap) : t;
      alongStops(pts, time, tr.speed, tr.max_accel, s.position, s.velocity);
      break;
    }
    case TranslationProfile::Kind::Evasive:
      s.position = start_ + evasive_translation_->integral(t);
      s.velocity = evasive_translation_->value(t);
      break;
  }
  return s;
}

}  // namespace sim
