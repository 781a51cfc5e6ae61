#include "tracker/estimation/spinning_robot_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <random>
#include <stdexcept>
#include <vector>

#include "tracker/core/angles.hpp"

namespace {

using tracker::ArmorMeasurement;
using tracker::SpinningRobotFilter;
using tracker::SpinningRobotFilterParams;

using tracker::kPi;
using tracker::wrapToPi;
constexpr double kFramePeriod = 0.01;  // s, 100 Hz camera
constexpr double kDeg = tracker::kDegToRad;

// Ground truth: a robot translating at constant velocity with a scripted spin.
struct TruthRobot {
  int armor_count = 4;
  Eigen::Vector3d start_center{4.0, -1.0, 0.10};  // m, z of armors 0 and 2
  Eigen::Vector3d velocity{0.0, 1.0, 0.0};        // m/s
  double r1 = 0.25, r2 = 0.20, dz = 0.05;         // m
  double swing_speed = 0.0;  // m/s: extra dodging velocity swing_speed * cos(pi t) along y
  double turn_time = 1e9;    // s: from then on the centre moves at velocity_after
  Eigen::Vector3d velocity_after = Eigen::Vector3d::Zero();
  double brake_time = 1e9;            // s: from then on the centre brakes at brake_accel to a stop
  double brake_accel = 0.0;           // m/s^2
  std::function<double(double)> yaw;  // rad, armor 0's heading at t
  std::function<double(double)> yaw_rate;  // rad/s

  Eigen::Vector3d center(double t) const {
    Eigen::Vector3d path = t < turn_time ? Eigen::Vector3d(velocity * t)
                                         : velocity * turn_time + velocity_after * (t - turn_time);
    if (t > brake_time) {
      const double speed = velocity.norm();
      const double s = std::min(t - brake_time, speed / brake_accel);
      path =
          velocity * brake_time + velocity.normalized() * (speed * s - 0.5 * brake_accel * s * s);
    }
    return start_center + path + Eigen::Vector3d(0, swing_speed * std::sin(kPi * t) / kPi, 0);
  }
  Eigen::Vector3d meanCenter(double t) const {
    return center(t) + Eigen::Vector3d(0, 0, armor_count == 4 ? 0.5 * dz : 0.0);
  }
  bool oddPair(int i) const { return armor_count == 4 && i % 2 == 1; }
  double armorYaw(int i, double t) const { return yaw(t) + 2.0 * kPi * i / armor_count; }
  Eigen::Vector3d armorPosition(int i, double t) const {
    const double a = armorYaw(i, t), r = oddPair(i) ? r2 : r1;
    return center(t) + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), oddPair(i) ? dz : 0.0);
  }
};

TruthRobot constantSpin(double rate) {
  TruthRobot robot;
  robot.yaw = [rate](double t) { return 0.3 + rate * t; };
  robot.yaw_rate = [rate](double) { return rate; };
  return robot;
}

// PnP-like noise: a few mm across the line of sight, centimetres along it; noisy plate yaw.
struct PnpNoise {
  double lateral_std = 0.003;  // m
  double depth_std = 0.02;     // m
  double yaw_std = 8.0 * kDeg;
  double max_facing = 60.0 * kDeg;  // plates turned further away are not detected
};

std::vector<ArmorMeasurement> observe(const TruthRobot& robot, double t, const PnpNoise& noise,
                                      std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<ArmorMeasurement> out;
  for (int i = 0; i < robot.armor_count; ++i) {
    const Eigen::Vector3d p = robot.armorPosition(i, t);
    const double yaw = robot.armorYaw(i, t);
    if (std::abs(wrapToPi(yaw - std::atan2(-p.y(), -p.x()))) > noise.max_facing) continue;
    const Eigen::Vector3d los = p.normalized();
    const Eigen::Vector3d e1 = los.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d e2 = los.cross(e1);
    ArmorMeasurement m;
    m.t = t;
    m.position = p + noise.depth_std * gauss(rng) * los +
                 noise.lateral_std * (gauss(rng) * e1 + gauss(rng) * e2);
    m.covariance = noise.depth_std * noise.depth_std * los * los.transpose() +
                   noise.lateral_std * noise.lateral_std *
                       (Eigen::Matrix3d::Identity() - los * los.transpose());
    m.yaw = wrapToPi(yaw + noise.yaw_std * gauss(rng));
    out.push_back(m);
  }
  return out;
}

struct RunStats {
  double center_rms = 0.0;        // m, over the evaluation window
  double yaw_rate_rel_rms = 0.0;  // relative
  double yaw_rate_rms = 0.0;      // rad/s
  double armor_rms = 0.0;         // m, predicted plate positions vs truth
  double radius_error_max = 0.0;  // m, |r_est - r_true| for both pairs at the end
  double dz_error = 0.0;          // m, at the end
  int resets = 0;                 // re-initialisations after the first
  bool finite = true;
};

// Runs the filter over [0, duration] and evaluates on [duration - window, duration].
RunStats run(const TruthRobot& robot, double duration, double window, uint64_t seed,
             const SpinningRobotFilterParams& params = {}, const PnpNoise& noise = {}) {
  SpinningRobotFilter filter(params);
  std::mt19937_64 rng(seed);
  RunStats stats;
  double center_sq = 0, rate_sq = 0, rate_abs_sq = 0, armor_sq = 0;
  int samples = 0, armor_samples = 0;
  const int frames = static_cast<int>(std::lround(duration / kFramePeriod));
  for (int k = 0; k <= frames; ++k) {
    const double t = k * kFramePeriod;
    filter.update(t, observe(robot, t, noise, rng));
    stats.resets += filter.lastUpdateReset() ? 1 : 0;
    const auto s = filter.state();
    stats.finite = stats.finite && s.center.allFinite() && std::isfinite(s.yaw_rate);
    if (t < duration - window - 1e-9 || !filter.initialized()) continue;
    center_sq += (filter.centerAt(t) - robot.meanCenter(t)).squaredNorm();
    const double rate = robot.yaw_rate(t);
    rate_sq += std::pow((s.yaw_rate - rate) / rate, 2);
    rate_abs_sq += std::pow(s.yaw_rate - rate, 2);
    ++samples;
    // The filter's armor 0 is whichever plate it first saw: match by nearest plate.
    for (const auto& a : filter.armorsAt(t)) {
      double best = 1e9;
      for (int i = 0; i < robot.armor_count; ++i)
        best = std::min(best, (a.position - robot.armorPosition(i, t)).norm());
      armor_sq += best * best;
      ++armor_samples;
    }
  }
  stats.center_rms = std::sqrt(center_sq / samples);
  stats.yaw_rate_rel_rms = std::sqrt(rate_sq / samples);
  stats.yaw_rate_rms = std::sqrt(rate_abs_sq / samples);
  stats.armor_rms = std::sqrt(armor_sq / armor_samples);
  // Radii and dz at the end, with the filter's labelling mapped onto the truth's.
  const auto armors = filter.armorsAt(duration);
  int truth_of_zero = 0;
  for (int i = 1; i < robot.armor_count; ++i)
    if ((armors[0].position - robot.armorPosition(i, duration)).norm() <
        (armors[0].position - robot.armorPosition(truth_of_zero, duration)).norm())
      truth_of_zero = i;
  const auto s = filter.state();
  const bool swapped = robot.oddPair(truth_of_zero);
  const double r1_true = swapped ? robot.r2 : robot.r1, r2_true = swapped ? robot.r1 : robot.r2;
  stats.radius_error_max = robot.armor_count == 4
                               ? std::max(std::abs(s.r1 - r1_true), std::abs(s.r2 - r2_true))
                               : std::abs(s.r1 - robot.r1);  // r2 is unused with 2 or 3 armors
  stats.dz_error = std::abs(s.dz - (swapped ? -robot.dz : robot.dz));
  return stats;
}

void print(const char* what, const RunStats& s) {
  std::cout << what << ": centre RMS " << s.center_rms * 100 << " cm, yaw-rate RMS "
            << s.yaw_rate_rel_rms * 100 << " % (" << s.yaw_rate_rms << " rad/s), plate RMS "
            << s.armor_rms * 100 << " cm, radius err " << s.radius_error_max * 100 << " cm, dz err "
            << s.dz_error * 100 << " cm, resets " << s.resets << "\n";
}

// The spin-acceleration state is what lets the filter follow a spin rate that swings; its price
// is a noisier rate on a steady spin: 0.26-0.30 rad/s RMS here at any rate, against 0.04-0.06 rad/s
// with yaw_jerk_noise 0 (FollowsASpinRateThatSwings shows the gain). The centre's acceleration
// state adds to it (0.33-0.41 rad/s): part of the centre's jumps at plate switches goes into the
// spin. In the closed loop both trades pay (docs/estimation.md).
constexpr double kSteadyRateRms = 0.45;  // rad/s

class SpinRate : public ::testing::TestWithParam<double> {};

TEST_P(SpinRate, RecoversYawRateAndCentreThroughArmorSwitches) {
  const double rate = GetParam();
  const RunStats s = run(constantSpin(rate), 3.0, 1.0, 42);
  print(("spin " + std::to_string(rate) + " rad/s").c_str(), s);
  EXPECT_TRUE(s.finite);
  EXPECT_EQ(s.resets, 0);
  EXPECT_LT(s.yaw_rate_rms, kSteadyRateRms);
  EXPECT_LT(s.center_rms, 0.02);
  EXPECT_LT(s.armor_rms, 0.03);
  EXPECT_LT(s.radius_error_max, 0.03);
  EXPECT_LT(s.dz_error, 0.03);
}

INSTANTIATE_TEST_SUITE_P(SpinningRobotFilter, SpinRate, ::testing::Values(2.0, 5.0, 10.0, -7.0));

TEST(SpinningRobotFilter, SpinDirectionReversalDoesNotBlowUp) {
  // +6 rad/s, then a 0.2 s linear ramp (60 rad/s^2) to -6 rad/s.
  TruthRobot robot;
  const double w = 6.0, t0 = 1.5, ramp = 0.2;
  robot.yaw_rate = [=](double t) {
    return t < t0 ? w : t < t0 + ramp ? w - 2.0 * w * (t - t0) / ramp : -w;
  };
  robot.yaw = [=](double t) {
    if (t < t0) return w * t;
    const double tau = std::min(t - t0, ramp);
    const double during = w * tau - w * tau * tau / ramp;
    return w * t0 + during - w * std::max(0.0, t - t0 - ramp);
  };
  const RunStats s = run(robot, 4.0, 1.0, 7);
  print("reversal +6 -> -6 rad/s", s);
  EXPECT_TRUE(s.finite);
  EXPECT_LT(s.yaw_rate_rel_rms, 0.07);  // measured 0.059
  EXPECT_LT(s.center_rms, 0.02);
  EXPECT_LT(s.armor_rms, 0.03);
}

TEST(SpinningRobotFilter, FollowsASpinRateThatSwings) {
  // 6 +- 4 rad/s over a 2 s period: up to 12.6 rad/s^2, as scenarios/regression/spin_swing.
  TruthRobot robot;
  const double mean = 6.0, amplitude = 4.0, w = kPi;
  robot.yaw_rate = [=](double t) { return mean + amplitude * std::sin(w * t); };
  robot.yaw = [=](double t) { return 0.3 + mean * t + amplitude / w * (1.0 - std::cos(w * t)); };
  SpinningRobotFilterParams constant_rate;  // the model without the acceleration state
  constant_rate.yaw_jerk_noise = 0.0;
  constant_rate.initial_yaw_accel_std = 0.0;
  const RunStats with_accel = run(robot, 5.0, 4.0, 12);
  const RunStats without = run(robot, 5.0, 4.0, 12, constant_rate);
  print("swing 6 +- 4 rad/s", with_accel);
  print("swing, constant-rate model", without);
  EXPECT_EQ(with_accel.resets, 0);
  EXPECT_LT(with_accel.yaw_rate_rms, 0.6);  // rad/s; measured 0.41, and 1.50 without
  EXPECT_LT(with_accel.yaw_rate_rms, 0.5 * without.yaw_rate_rms);
  EXPECT_LT(with_accel.armor_rms, 0.03);
}

TEST(SpinningRobotFilter, FollowsADodgingSpinningRobot) {
  TruthRobot robot = constantSpin(5.0);
  robot.velocity.setZero();
  robot.swing_speed = 1.0;  // +-1 m/s sideways, up to pi m/s^2
  const RunStats s = run(robot, 4.0, 2.0, 8);
  print("dodging +-1 m/s, spin 5 rad/s", s);
  EXPECT_EQ(s.resets, 0);
  // Part of the dodge's sideways acceleration is taken for spin acceleration: 0.83 rad/s RMS
  // (0.11 rad/s without the acceleration state).
  EXPECT_LT(s.yaw_rate_rms, 1.0);
  EXPECT_LT(s.center_rms, 0.02);
}

TEST(SpinningRobotFilter, KeepsTheSpinThroughATurnAtAWaypoint) {
  // scenarios/regression/match_like's first corner: 1.5 m/s turned through 169 deg at once.
  TruthRobot robot = constantSpin(7.0);
  robot.velocity = Eigen::Vector3d(0.62, 1.37, 0.0);
  robot.turn_time = 1.0;
  robot.velocity_after = Eigen::Vector3d(-0.86, -1.23, 0.0);
  SpinningRobotFilterParams spin_only;  // the old reopening: yaw and spin only
  spin_only.reopen_velocity_std = 0.0;
  const RunStats reopened = run(robot, 1.3, 0.3, 21);
  const RunStats restarted = run(robot, 1.3, 0.3, 21, spin_only);
  print("turn at 1 s, reopened", reopened);
  print("turn at 1 s, spin only", restarted);
  // Measured over the 0.3 s after the turn: plate RMS 2.8 cm and spin rate 1.7 rad/s RMS, against
  // 8.8 cm and 4.4 rad/s for the restart.
  EXPECT_EQ(reopened.resets, 0);   // the velocity re-fixed in place, radii and spin kept
  EXPECT_EQ(restarted.resets, 1);  // after max_inconsistent_frames, a fresh start
  EXPECT_LT(reopened.center_rms, 0.03);
  EXPECT_LT(reopened.armor_rms, 0.04);
  EXPECT_LT(reopened.armor_rms, 0.5 * restarted.armor_rms);
  EXPECT_LT(reopened.yaw_rate_rms, 0.5 * restarted.yaw_rate_rms);
}

// RMS (m) of the centre predicted `lead` s ahead against the truth then, over the frames from
// t0 to t1, and the farthest the prediction passed the truth's stop along the path (m).
struct LeadStats {
  double rms = 0.0, overshoot = 0.0;
};

LeadStats predictAhead(const TruthRobot& robot, double lead, double t0, double t1,
                       const SpinningRobotFilterParams& params, uint64_t seed) {
  SpinningRobotFilter filter(params);
  std::mt19937_64 rng(seed);
  const Eigen::Vector3d stop = robot.meanCenter(1e6), along = robot.velocity.normalized();
  LeadStats stats;
  double sq = 0.0;
  int samples = 0;
  for (int k = 0; k * kFramePeriod <= t1 + 1e-9; ++k) {
    const double t = k * kFramePeriod;
    filter.update(t, observe(robot, t, PnpNoise{}, rng));
    if (t < t0 - 1e-9) continue;
    const Eigen::Vector3d predicted = filter.centerAt(t + lead);
    sq += (predicted - robot.meanCenter(t + lead)).head<2>().squaredNorm();
    ++samples;
    stats.overshoot = std::max(stats.overshoot, (predicted - stop).head<2>().dot(along.head<2>()));
  }
  stats.rms = std::sqrt(sq / samples);
  return stats;
}

TEST(SpinningRobotFilter, TheLeadOfABrakingRobotEndsAtRest) {
  // A robot spinning 5 rad/s at 4 m brakes from 1.5 m/s at the 4 m/s^2 grip limit, as at a
  // waypoint (scenarios/regression/translate_waypoints): its centre predicted a shot's flight
  // (0.25 s) ahead, from the start of braking to 0.25 s after it stopped.
  TruthRobot robot = constantSpin(5.0);
  robot.velocity = Eigen::Vector3d(0.0, 1.5, 0.0);
  robot.brake_time = 1.0;
  robot.brake_accel = 4.0;
  SpinningRobotFilterParams constant_velocity;  // no acceleration state
  constant_velocity.accel_jerk_noise_xy = 0.0;
  constant_velocity.initial_accel_std_xy = 0.0;
  const LeadStats constant = predictAhead(robot, 0.25, 1.0, 1.625, constant_velocity, 31);
  const LeadStats braking = predictAhead(robot, 0.25, 1.0, 1.625, {}, 31);
  std::cout << "0.25 s ahead while braking: constant velocity " << constant.rms * 100 << " cm RMS, "
            << constant.overshoot * 100 << " cm past the stop; with the acceleration "
            << braking.rms * 100 << " cm RMS, " << braking.overshoot * 100 << " cm past the stop\n";
  // Measured: 9.3 cm RMS and 18.4 cm past the stop (the velocity still lags when the robot has
  // stopped), against 16.4 and 27.7 cm at constant velocity.
  EXPECT_LT(braking.rms, 0.75 * constant.rms);
  EXPECT_LT(braking.overshoot, 0.75 * constant.overshoot);
}

TEST(SpinningRobotFilter, OutpostWithThreeArmors) {
  TruthRobot outpost = constantSpin(0.8 * kPi);
  outpost.armor_count = 3;
  outpost.r1 = outpost.r2 = 0.2765;
  outpost.dz = 0.0;
  outpost.velocity.setZero();
  outpost.start_center = Eigen::Vector3d(5.0, 0.5, 1.0);
  SpinningRobotFilterParams p;
  p.armor_count = 3;
  const RunStats s = run(outpost, 4.0, 1.0, 3, p);
  print("outpost 0.8 pi rad/s", s);
  EXPECT_EQ(s.resets, 0);
  EXPECT_LT(s.yaw_rate_rms, kSteadyRateRms);
  EXPECT_LT(s.center_rms, 0.02);
  EXPECT_LT(s.radius_error_max, 0.03);

  // It stands on the ground: the same run without the centre-acceleration state is the same run.
  SpinningRobotFilterParams still = p;
  still.accel_jerk_noise_xy = 0.0;
  still.initial_accel_std_xy = 0.0;
  const RunStats without = run(outpost, 4.0, 1.0, 3, still);
  EXPECT_EQ(s.center_rms, without.center_rms);
  EXPECT_EQ(s.yaw_rate_rms, without.yaw_rate_rms);
}

TEST(SpinningRobotFilter, ArmorPredictionCarriesVelocityAndFacing) {
  const TruthRobot robot = constantSpin(5.0);
  SpinningRobotFilter filter;
  std::mt19937_64 rng(11);
  for (int k = 0; k <= 300; ++k)
    filter.update(k * kFramePeriod, observe(robot, k * kFramePeriod, {}, rng));
  const double t = 3.0 + 0.05;  // 50 ms ahead, as the aim stage asks
  for (const auto& a : filter.armorsAt(t)) {
    EXPECT_TRUE(a.yaw_known);
    int nearest = 0;
    for (int i = 1; i < 4; ++i)
      if ((a.position - robot.armorPosition(i, t)).norm() <
          (a.position - robot.armorPosition(nearest, t)).norm())
        nearest = i;
    // The steady spin's rate noise (kSteadyRateRms) shows 50 ms ahead: measured 4.0 cm, 5.2 deg.
    EXPECT_LT((a.position - robot.armorPosition(nearest, t)).norm(), 0.05);
    EXPECT_LT(std::abs(wrapToPi(a.yaw - robot.armorYaw(nearest, t))), 7.0 * kDeg);
    // Plate velocity = centre velocity + spin x lever arm (~1.25 m/s at 5 rad/s, 0.25 m).
    const double h = 1e-4;
    const Eigen::Vector3d v_true =
        (robot.armorPosition(nearest, t + h) - robot.armorPosition(nearest, t - h)) / (2 * h);
    EXPECT_LT((a.velocity - v_true).norm(), 0.45);  // measured 0.24-0.36 m/s
  }
}

TEST(SpinningRobotFilter, IsDeterministic) {
  const RunStats a = run(constantSpin(5.0), 2.0, 1.0, 99);
  const RunStats other = run(constantSpin(5.0), 2.0, 1.0, 100);  // must change nothing below
  const RunStats b = run(constantSpin(5.0), 2.0, 1.0, 99);
  EXPECT_EQ(a.center_rms, b.center_rms);
  EXPECT_EQ(a.yaw_rate_rel_rms, b.yaw_rate_rel_rms);
  EXPECT_EQ(a.armor_rms, b.armor_rms);
  EXPECT_EQ(a.radius_error_max, b.radius_error_max);
  EXPECT_EQ(a.dz_error, b.dz_error);
  EXPECT_EQ(a.resets, b.resets);

  // Pinned to this seed's result, so that a dependence on anything but the inputs (process
  // start, addresses, uninitialised state) fails across processes too; relative 1e-9 allows
  // for another compiler's rounding. Regenerate after an intended change of the filter or of
  // this file's truth/noise model from the values printed on failure.
  const auto near = [](double actual, double golden) {
    return std::abs(actual - golden) <= 1e-9 * std::abs(golden);
  };
  EXPECT_TRUE(near(a.center_rms, 0.010318199932459885)) << std::setprecision(17) << a.center_rms;
  EXPECT_TRUE(near(a.yaw_rate_rel_rms, 0.072346085525036311))
      << std::setprecision(17) << a.yaw_rate_rel_rms;
  EXPECT_TRUE(near(a.armor_rms, 0.012730479360641254)) << std::setprecision(17) << a.armor_rms;
  EXPECT_EQ(a.resets, 0);

  // Another seed gives other noise and other errors: the comparisons above are not vacuous.
  // (Measured: 3 % to 6 % apart.)
  EXPECT_GT(std::abs(other.center_rms - a.center_rms), 0.01 * a.center_rms);
  EXPECT_GT(std::abs(other.yaw_rate_rel_rms - a.yaw_rate_rel_rms), 0.01 * a.yaw_rate_rel_rms);
  EXPECT_GT(std::abs(other.armor_rms - a.armor_rms), 0.01 * a.armor_rms);
}

TEST(SpinningRobotFilter, ReinitialisesWhenTheTargetJumps) {
  TruthRobot robot = constantSpin(5.0);
  SpinningRobotFilter filter;
  std::mt19937_64 rng(5);
  int resets = 0;
  double t = 0.0;
  for (int k = 0; k < 150; ++k, t += kFramePeriod) filter.update(t, observe(robot, t, {}, rng));
  robot.start_center += Eigen::Vector3d(1.5, 1.0, 0.0);  // another robot from now on
  for (int k = 0; k < 150; ++k, t += kFramePeriod) {
    filter.update(t, observe(robot, t, {}, rng));
    resets += filter.lastUpdateReset() ? 1 : 0;
  }
  EXPECT_EQ(resets, 1);
  EXPECT_LT((filter.centerAt(t) - robot.meanCenter(t)).norm(), 0.05);
}

TEST(SpinningRobotFilter, DropsTheEstimateAfterALongGapAndWhenTimeRunsBackwards) {
  const TruthRobot robot = constantSpin(5.0);
  SpinningRobotFilter filter;
  std::mt19937_64 rng(6);
  EXPECT_FALSE(filter.initialized());
  EXPECT_TRUE(filter.armorsAt(0.0).empty());
  filter.update(0.0, observe(robot, 0.0, {}, rng));
  EXPECT_TRUE(filter.initialized());
  EXPECT_FALSE(filter.lastUpdateReset());  // the first initialisation is not a reset
  EXPECT_EQ(filter.armorsAt(0.0).size(), 4u);
  filter.update(0.2, {});
  EXPECT_TRUE(filter.initialized());  // within max_gap (0.5 s)
  filter.update(0.6, {});
  EXPECT_FALSE(filter.initialized());  // 0.6 s without a plate
  filter.update(1.0, observe(robot, 1.0, {}, rng));
  filter.update(0.9, observe(robot, 0.9, {}, rng));
  EXPECT_TRUE(filter.lastUpdateReset());
  EXPECT_TRUE(filter.initialized());
}

TEST(SpinningRobotFilter, RejectsBadParams) {
  SpinningRobotFilterParams p;
  p.armor_count = 5;
  EXPECT_THROW(SpinningRobotFilter{p}, std::invalid_argument);
  p = {};
  p.min_radius = 0.5;
  EXPECT_THROW(SpinningRobotFilter{p}, std::invalid_argument);
  p = {};
  p.yaw_measurement_std = 0.0;
  EXPECT_THROW(SpinningRobotFilter{p}, std::invalid_argument);
  p = {};
  p.yaw_accel_time_constant = 0.0;
  EXPECT_THROW(SpinningRobotFilter{p}, std::invalid_argument);
  p = {};
  p.yaw_jerk_noise = -1.0;
  EXPECT_THROW(SpinningRobotFilter{p}, std::invalid_argument);
  p = {};
  p.reopen_velocity_std = -1.0;
  EXPECT_THROW(SpinningRobotFilter{p}, std::invalid_argument);
}

}  // namespace
