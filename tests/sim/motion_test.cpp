// ScriptedMotion against closed forms, and its rates against numerical derivatives.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sim/world/motion.hpp"
#include "tracker/core/angles.hpp"

namespace sim {
namespace {

using tracker::kPi;

SpinProfile spinOf(SpinProfile::Kind kind, double rate) {
  SpinProfile s;
  s.kind = kind;
  s.rate = rate;
  return s;
}

ScriptedMotion spinning(const SpinProfile& spin, uint64_t seed = 1) {
  return ScriptedMotion(spin, TranslationProfile{}, Eigen::Vector2d(4, 0), 0.3, seed);
}

ScriptedMotion moving(const TranslationProfile& tr) {
  return ScriptedMotion(SpinProfile{}, tr, Eigen::Vector2d(4, 1), 0.0, 1);
}

// Central difference of yaw vs the reported yaw rate, at times away from rate kinks.
void expectYawRateIsDerivative(const ScriptedMotion& m, double t, double tol) {
  const double h = 1e-6;
  const double numeric = (m.at(t + h).yaw - m.at(t - h).yaw) / (2 * h);
  EXPECT_NEAR(m.at(t).yaw_rate, numeric, tol) << "t=" << t;
}

void expectVelocityIsDerivative(const ScriptedMotion& m, double t, double tol) {
  const double h = 1e-6;
  const Eigen::Vector2d numeric = (m.at(t + h).position - m.at(t - h).position) / (2 * h);
  EXPECT_NEAR((m.at(t).velocity - numeric).norm(), 0.0, tol) << "t=" << t;
}

TEST(MotionSpin, ConstantYawIsLinear) {
  const auto m = spinning(spinOf(SpinProfile::Kind::Constant, 5.0));
  EXPECT_DOUBLE_EQ(m.at(0.0).yaw, 0.3);
  EXPECT_NEAR(m.at(2.5).yaw, 0.3 + 12.5, 1e-12);
  EXPECT_DOUBLE_EQ(m.at(1.0).yaw_rate, 5.0);
  expectYawRateIsDerivative(m, 1.234, 1e-6);
}

TEST(MotionSpin, SinusoidalYawIsExactIntegral) {
  SpinProfile s = spinOf(SpinProfile::Kind::Sinusoidal, 6.0);
  s.amplitude = 2.0;
  s.period = 1.5;
  const auto m = spinning(s);
  const double w = 2 * kPi / 1.5;
  for (double t : {0.0, 0.2, 0.75, 1.1, 3.3}) {
    EXPECT_NEAR(m.at(t).yaw, 0.3 + 6.0 * t + 2.0 / w * (1 - std::cos(w * t)), 1e-12) << t;
    EXPECT_NEAR(m.at(t).yaw_rate, 6.0 + 2.0 * std::sin(w * t), 1e-12) << t;
  }
  for (double t : {0.1, 0.6, 1.9, 2.7}) expectYawRateIsDerivative(m, t, 1e-5);
  // After a whole period the sinusoid's contribution integrates to zero.
  EXPECT_NEAR(m.at(1.5).yaw, 0.3 + 9.0, 1e-12);
}

TEST(MotionSpin, ReversingIsTriangleWave) {
  SpinProfile s = spinOf(SpinProfile::Kind::Reversing, 4.0);
  s.period = 0.5;
  const auto m = spinning(s);
  EXPECT_NEAR(m.at(0.25).yaw, 0.3 + 1.0, 1e-12);
  EXPECT_NEAR(m.at(0.5).yaw, 0.3 + 2.0, 1e-12);  // peak at the first reversal
  EXPECT_NEAR(m.at(0.75).yaw, 0.3 + 1.0, 1e-12);
  EXPECT_NEAR(m.at(1.0).yaw, 0.3, 1e-12);              // back after two periods
  EXPECT_NEAR(m.at(2.6).yaw, 0.3 + 2.0 - 0.4, 1e-12);  // 0.1 s after the 5th reversal
  EXPECT_DOUBLE_EQ(m.at(0.3).yaw_rate, 4.0);
  EXPECT_DOUBLE_EQ(m.at(0.7).yaw_rate, -4.0);
  EXPECT_DOUBLE_EQ(m.at(1.2).yaw_rate, 4.0);
  for (double t : {0.1, 0.6, 1.3, 1.8}) expectYawRateIsDerivative(m, t, 1e-6);
}

SpinProfile randomSpin() {
  SpinProfile s;
  s.kind = SpinProfile::Kind::Random;
  s.min_rate = 3.0;
  s.max_rate = 9.0;
  s.hold = 0.4;
  return s;
}

TEST(MotionSpin, RandomIsDeterministicPerSeed) {
  const auto a = spinning(randomSpin(), 42), b = spinning(randomSpin(), 42);
  const auto c = spinning(randomSpin(), 43);
  int differing = 0;
  for (double t = 0.0; t < 10.0; t += 0.137) {
    EXPECT_EQ(a.at(t).yaw, b.at(t).yaw);  // bit-identical
    EXPECT_EQ(a.at(t).yaw_rate, b.at(t).yaw_rate);
    if (a.at(t).yaw_rate != c.at(t).yaw_rate) ++differing;
  }
  EXPECT_GT(differing, 60);  // of 73 samples: another seed gives another profile
}

TEST(MotionSpin, RandomRatesWithinBoundsAndVarying) {
  const auto m = spinning(randomSpin(), 7);
  double lo = 1e9, hi = -1e9;
  for (double t = 0.0; t < 600.0; t += 0.01) {
    const double r = m.at(t).yaw_rate;
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  EXPECT_GE(lo, 3.0);
  EXPECT_LE(hi, 9.0);
  EXPECT_LT(lo, 3.5);  // 1500 uniform draws cover the range
  EXPECT_GT(hi, 8.5);
  EXPECT_EQ(m.at(700.0).yaw_rate, m.at(650.0).yaw_rate);  // past the horizon: held
}

TEST(MotionSpin, RandomYawIsIntegralOfRate) {
  const auto m = spinning(randomSpin(), 11);
  for (double t : {0.05, 0.5, 0.93, 5.01, 123.45}) expectYawRateIsDerivative(m, t, 1e-5);
  // Trapezoid integration of the piecewise-linear rate on a fine grid matches the yaw.
  const int steps = 73000;
  const double T = 7.3, dt = T / steps;
  double yaw = 0.3;
  for (int i = 0; i < steps; ++i)
    yaw += 0.5 * dt * (m.at(i * dt).yaw_rate + m.at((i + 1) * dt).yaw_rate);
  EXPECT_NEAR(m.at(T).yaw, yaw, 1e-6);
  // Continuous across knots.
  EXPECT_NEAR(m.at(0.8 - 1e-9).yaw, m.at(0.8 + 1e-9).yaw, 1e-7);
}

TEST(MotionTranslation, StaticAndConstantVelocity) {
  EXPECT_EQ(moving(TranslationProfile{}).at(3.0).position, Eigen::Vector2d(4, 1));
  TranslationProfile tr;
  tr.kind = TranslationProfile::Kind::ConstantVelocity;
  tr.velocity = Eigen::Vector2d(0.5, -1.0);
  const auto m = moving(tr);
  EXPECT_NEAR((m.at(2.0).position - Eigen::Vector2d(5.0, -1.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(m.at(2.0).velocity, Eigen::Vector2d(0.5, -1.0));
}

TEST(MotionTranslation, StrafeIsSinusoidAlongNormalisedAxis) {
  TranslationProfile tr;
  tr.kind = TranslationProfile::Kind::Strafe;
  tr.axis = Eigen::Vector2d(0, 2);  // normalised by the motion too
  tr.amplitude = 0.8;
  tr.period = 2.0;
  const auto m = moving(tr);
  EXPECT_NEAR((m.at(0.5).position - Eigen::Vector2d(4, 1.8)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.at(1.5).position - Eigen::Vector2d(4, 0.2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.at(0.0).velocity.y(), 0.8 * kPi, 1e-12);
  for (double t : {0.1, 0.7, 1.3}) expectVelocityIsDerivative(m, t, 1e-6);
}

// Start (4, 1), then 3 m east and 4 m north, at 2 m/s and 4 m/s^2: each leg ramps up in
// 0.5 s over 0.5 m, cruises, and brakes to rest at its waypoint (2.0 s and 2.5 s legs).
TEST(MotionTranslation, WaypointsAreStopsReachedAtTheGripLimit) {
  TranslationProfile tr;
  tr.kind = TranslationProfile::Kind::Waypoints;
  tr.waypoints = {Eigen::Vector2d(7, 1), Eigen::Vector2d(7, 5)};
  tr.speed = 2.0;
  tr.max_accel = 4.0;
  const auto m = moving(tr);
  const auto expectAt = [&](double t, Eigen::Vector2d position, Eigen::Vector2d velocity) {
    EXPECT_NEAR((m.at(t).position - position).norm(), 0.0, 1e-12) << "t=" << t;
    EXPECT_NEAR((m.at(t).velocity - velocity).norm(), 0.0, 1e-12) << "t=" << t;
  };
  expectAt(0.0, {4, 1}, {0, 0});
  expectAt(0.25, {4.125, 1}, {1, 0});  // accelerating
  expectAt(1.0, {5.5, 1}, {2, 0});     // cruising
  expectAt(1.75, {6.875, 1}, {1, 0});  // braking
  expectAt(2.0, {7, 1}, {0, 0});       // at rest on the corner
  expectAt(3.25, {7, 3}, {0, 2});
  expectAt(10.0, {7, 5}, {0, 0});
  for (double t : {0.1, 0.4, 1.2, 1.9, 2.3, 4.2}) expectVelocityIsDerivative(m, t, 1e-6);
  // Never faster than the speed, never harder than the grip limit.
  for (double t = 0.0; t < 5.0; t += 0.01) {
    EXPECT_LE(m.at(t).velocity.norm(), 2.0 + 1e-12) << "t=" << t;
    EXPECT_LE((m.at(t + 0.01).velocity - m.at(t).velocity).norm() / 0.01, 4.0 + 1e-9) << "t=" << t;
  }
}

TEST(MotionTranslation, AShortLegPeaksBelowTheSpeed) {
  TranslationProfile tr;
  tr.kind = TranslationProfile::Kind::Waypoints;
  tr.waypoints = {Eigen::Vector2d(4.25, 1)};  // 0.25 m: peaks at sqrt(0.25 x 4) = 1 m/s
  tr.speed = 2.0;
  tr.max_accel = 4.0;
  const auto m = moving(tr);
  EXPECT_NEAR(m.at(0.25).velocity.x(), 1.0, 1e-12);
  EXPECT_NEAR(m.at(0.25).position.x(), 4.125, 1e-12);
  EXPECT_NEAR(m.at(0.5).position.x(), 4.25, 1e-12);
  EXPECT_EQ(m.at(0.6).velocity, Eigen::Vector2d::Zero());
}

TEST(MotionTranslation, WaypointsLoopReturnsToStart) {
  TranslationProfile tr;
  tr.kind = TranslationProfile::Kind::Waypoints;
  tr.waypoints = {Eigen::Vector2d(7, 1), Eigen::Vector2d(7, 5)};  // loop legs 3, 4 and 5 m
  tr.speed = 2.0;
  tr.max_accel = 4.0;
  tr.loop = true;
  const auto m = moving(tr);
  // The lap takes 2.0 + 2.5 + 3.0 s; 1.5 s into the closing 5 m leg from (7, 5) to (4, 1) is
  // 2.5 m along it, at full speed.
  EXPECT_NEAR((m.at(6.0).position - Eigen::Vector2d(7 - 1.5, 5 - 2.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.at(6.0).velocity - Eigen::Vector2d(-1.2, -1.6)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.at(7.5 + 1.0).position - m.at(1.0).position).norm(), 0.0, 1e-9);
}

TEST(MotionErrors, BadProfilesAndTimesAreRejected) {
  SpinProfile s = randomSpin();
  s.min_rate = 10.0;
  EXPECT_THROW(spinning(s), std::invalid_argument);
  TranslationProfile tr;
  tr.kind = TranslationProfile::Kind::Waypoints;
  tr.speed = 0.0;
  EXPECT_THROW(moving(tr), std::invalid_argument);
  tr.speed = 1.0;
  tr.max_accel = 0.0;
  EXPECT_THROW(moving(tr), std::invalid_argument);
  const auto m = moving(TranslationProfile{});
  EXPECT_THROW(m.at(-0.1), std::invalid_argument);
}

}  // namespace
}  // namespace sim
