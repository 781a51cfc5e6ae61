// Attitude EKF against analytic attitude trajectories with a BMI088-like noise model.
#include "tracker/estimation/attitude_ekf.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <random>

#include "tracker/core/angles.hpp"

namespace tracker {
namespace {

constexpr double kDeg = kDegToRad;
constexpr double kGravity = 9.81;
constexpr int64_t kImuPeriodNs = 1'000'000;  // 1 kHz
#ifndef SEEDS
#define SEEDS \
  { 1u, 2u, 3u }
#endif

using AttitudeFn = std::function<Eigen::Quaterniond(double)>;
using AccelFn = std::function<Eigen::Vector3d(double)>;

Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q);
  return aa.angle() * aa.axis();
}

// Body rate of q(t) by a central difference of the log map (error O(h^2), h = 1 us).
Eigen::Vector3d bodyRate(const AttitudeFn& attitude, double t) {
  constexpr double h = 1e-6;
  const Eigen::Quaterniond dq = attitude(t - h).conjugate() * attitude(t + h);
  return rotationVector(dq) / (2.0 * h);
}

// Angle between the true and the estimated gravity direction in b: roll/pitch error, yaw-free.
double tiltError(const Eigen::Quaterniond& q_true, const Eigen::Quaterniond& q_est) {
  const Eigen::Vector3d up_true = q_true.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up_est = q_est.conjugate() * Eigen::Vector3d::UnitZ();
  return std::atan2(up_true.cross(up_est).norm(), up_true.dot(up_est));
}

// Generates gyro = rate + turn-on bias + white noise, accel = C_n^b (g e_z + a_n) + white noise.
class SyntheticImu {
 public:
  SyntheticImu(AttitudeFn attitude, AccelFn linear_accel_n, uint64_t seed)
      : attitude_(std::move(attitude)), linear_accel_n_(std::move(linear_accel_n)), rng_(seed) {
    std::uniform_real_distribution<double> bias_dist(-1.0 * kDeg, 1.0 * kDeg);
    for (int i = 0; i < 3; ++i) bias_(i) = bias_dist(rng_);
  }

  ImuSample sample(int64_t k) {
    const double dt = 1e-9 * kImuPeriodNs;
    const double t = k * dt;
    std::normal_distribution<double> gyro_noise(0.0, 2.44e-4 / std::sqrt(dt));
    std::normal_distribution<double> accel_noise(0.0, 1.5e-3 / std::sqrt(dt));
    ImuSample s;
    s.t_ns = k * kImuPeriodNs;
    s.gyro = bodyRate(attitude_, t) + bias_;
    const Eigen::Vector3d specific_force_n = Eigen::Vector3d(0, 0, kGravity) + linear_accel_n_(t);
    s.accel = attitude_(t).conjugate() * specific_force_n;
    for (int i = 0; i < 3; ++i) {
      s.gyro(i) += gyro_noise(rng_);
      s.accel(i) += accel_noise(rng_);
    }
    return s;
  }

  Eigen::Quaterniond attitude(int64_t k) const { return attitude_(1e-9 * k * kImuPeriodNs); }
  const Eigen::Vector3d& bias() const { return bias_; }
  void setBias(const Eigen::Vector3d& bias) { bias_ = bias; }

 private:
  AttitudeFn attitude_;
  AccelFn linear_accel_n_;
  std::mt19937_64 rng_;
  Eigen::Vector3d bias_;
};

Eigen::Vector3d noLinearAccel(double) { return Eigen::Vector3d::Zero(); }

Eigen::Quaterniond zyx(double yaw, double pitch, double roll) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

// Yaw, pitch and roll swinging together: peak body rates ~10 rad/s about changing axes.
Eigen::Quaterniond swingingGimbal(double t) {
  return zyx(1.2 * std::sin(2 * kPi * 1.3 * t), 0.4 * std::sin(2 * kPi * 2.5 * t + 0.5),
             0.3 * std::sin(2 * kPi * 4.0 * t + 1.0));
}

// A constant 10 rad/s body rate about a tilted axis, starting tilted.
Eigen::Quaterniond tiltedSpin(double t) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, 1.0, 0.5).normalized();
  return zyx(0.0, 0.2, -0.1) * Eigen::Quaterniond(Eigen::AngleAxisd(10.0 * t, axis));
}

struct RunStats {
  double max_tilt_error = 0.0;  // after the settle time
  int64_t rejected = 0;
  int64_t samples = 0;
};

RunStats run(AttitudeEkf& ekf, SyntheticImu& imu, int64_t first, int64_t count, int64_t settle) {
  RunStats stats;
  for (int64_t k = first; k < first + count; ++k) {
    EXPECT_TRUE(ekf.update(imu.sample(k)));
    if (k - first < settle) continue;
    stats.max_tilt_error = std::max(stats.max_tilt_error, tiltError(imu.attitude(k), ekf.q_nb()));
    stats.rejected += ekf.lastAccelRejected() ? 1 : 0;
    ++stats.samples;
  }
  return stats;
}

TEST(AttitudeEkfTest, FirstSampleSetsRollPitchAndZeroYaw) {
  AttitudeEkf ekf;
  const Eigen::Quaterniond q_true = zyx(0.0, 0.2, -0.15);
  ImuSample s;
  s.t_ns = 5;
  s.accel = q_true.conjugate() * Eigen::Vector3d(0, 0, kGravity);
  ASSERT_TRUE(ekf.update(s));
  ASSERT_TRUE(ekf.initialized());
  EXPECT_LT(q_true.angularDistance(ekf.q_nb()), 1e-12);
}

TEST(AttitudeEkfTest, StaticTiltConvergesAndFindsHorizontalBias) {
  for (uint64_t seed : SEEDS) {
    AttitudeEkf ekf;
    SyntheticImu imu([](double) { return zyx(0.3, 0.2, -0.15); }, noLinearAccel, seed + 10);
    const RunStats stats = run(ekf, imu, 0, 20'000, 1'000);
    EXPECT_LT(stats.max_tilt_error, 0.5 * kDeg);
    // At rest only the bias components perpendicular to gravity are observable.
    const Eigen::Vector3d up_b = imu.attitude(20'000).conjugate() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d bias_error = ekf.gyroBias() - imu.bias();
    const Eigen::Vector3d horizontal_error = bias_error - bias_error.dot(up_b) * up_b;
    EXPECT_LT(horizontal_error.norm(), 0.1 * kDeg)
        << "seed " << seed << " bias error " << bias_error.transpose();
  }
}

TEST(AttitudeEkfTest, SwingingGimbalKeepsTiltAndConvergesBias) {
  for (uint64_t seed : SEEDS) {
    AttitudeEkf ekf;
    SyntheticImu imu(swingingGimbal, noLinearAccel, seed);
    const RunStats stats = run(ekf, imu, 0, 30'000, 2'000);
    EXPECT_LT(stats.max_tilt_error, 0.5 * kDeg) << "seed " << seed;
    // The gate is a 99 % quantile: a consistent (or conservative) filter rejects <= ~1 %.
    EXPECT_LT(static_cast<double>(stats.rejected) / stats.samples, 0.03) << "seed " << seed;
    const Eigen::Vector3d bias_error = ekf.gyroBias() - imu.bias();
    const Eigen::Vector3d bias_std = ekf.covariance().diagonal().tail<3>().cwiseSqrt();
    EXPECT_LT(bias_error.head<2>().cwiseAbs().maxCoeff(), 0.1 * kDeg)
        << "seed " << seed << " bias error " << bias_error.transpose() / kDeg << " deg/s";
    // b.z stays within ~30 deg of vertical here, so its bias is only weakly observable:
    // require that it was learned (std far below the 1 deg/s prior) and is consistent.
    EXPECT_LT(bias_std.z(), 0.1 * kDeg);
    EXPECT_LT(std::abs(bias_error.z()), 4.0 * bias_std.z())
        << "seed " << seed << " bias z error " << bias_error.z() / kDeg << " deg/s, std "
        << bias_std.z() / kDeg;
  }
}

TEST(AttitudeEkfTest, TenRadPerSecondSpinAboutTiltedAxis) {
  for (uint64_t seed : SEEDS) {
    AttitudeEkf ekf;
    SyntheticImu imu(tiltedSpin, noLinearAccel, seed + 6);
    const RunStats stats = run(ekf, imu, 0, 40'000, 2'000);
    EXPECT_LT(stats.max_tilt_error, 0.5 * kDeg);
    const Eigen::Vector3d bias_error = ekf.gyroBias() - imu.bias();
    EXPECT_LT(bias_error.cwiseAbs().maxCoeff(), 0.1 * kDeg)
        << "seed " << seed << " bias error " << bias_error.transpose() / kDeg << " deg/s";
  }
}

// 8 m/s^2 horizontal + 3 m/s^2 vertical for 0.5 s after 10 s of convergence.
Eigen::Vector3d accelerationBurst(double t) {
  return (t >= 10.0 && t < 10.5) ? Eigen::Vector3d(8.0, 0.0, 3.0) : Eigen::Vector3d::Zero();
}

Eigen::Quaterniond slowSwing(double t) {
  return zyx(0.5 * std::sin(t), 0.1 * std::sin(0.7 * t), 0.05);
}

TEST(AttitudeEkfTest, GateRejectsLinearAccelerationBurst) {
  AttitudeEkf ekf;
  SyntheticImu imu(slowSwing, accelerationBurst, 5);
  run(ekf, imu, 0, 10'000, 0);
  const int64_t rejected_before = ekf.rejectedAccelCount();
  const RunStats burst = run(ekf, imu, 10'000, 500, 0);
  EXPECT_GE(ekf.rejectedAccelCount() - rejected_before, 495);  // of 500 burst samples
  EXPECT_LT(burst.max_tilt_error, 1.0 * kDeg);
  const RunStats after = run(ekf, imu, 10'500, 2'000, 0);
  EXPECT_LT(after.max_tilt_error, 1.0 * kDeg);
  EXPECT_LT(after.rejected, 60);  // back to accepting once the burst is over
}

TEST(AttitudeEkfTest, WithoutTheGateTheBurstCorruptsTilt) {
  // Control for the test above: the same stream, gate disabled, does exceed 1 deg.
  AttitudeEkfParams params;
  params.accel_gate_chi2 = 1e30;
  AttitudeEkf ekf(params);
  SyntheticImu imu(slowSwing, accelerationBurst, 5);
  run(ekf, imu, 0, 10'000, 0);
  const RunStats burst = run(ekf, imu, 10'000, 500, 0);
  EXPECT_GT(burst.max_tilt_error, 1.0 * kDeg);
}

// Our chassis strafing 0.5 m either side with a 2 s period: up to 4.9 m/s^2 sideways.
Eigen::Vector3d strafe(double t) {
  const double w = kPi;
  return Eigen::Vector3d(0.0, -0.5 * w * w * std::sin(w * t), 0.0);
}

// Tilt RMS over a 3 s strafe, with the gyro bias a boot calibration leaves (0.01 deg/s).
double strafeTiltRms(double turn_on_bias_prior, uint64_t seed) {
  AttitudeEkfParams params;
  params.gyro_turn_on_bias_std = turn_on_bias_prior;
  AttitudeEkf ekf(params);
  SyntheticImu imu(slowSwing, strafe, seed);
  imu.setBias(Eigen::Vector3d(1.5e-4, -1.0e-4, 1.2e-4));
  double sum_sq = 0.0;
  constexpr int64_t kSamples = 3'000;
  for (int64_t k = 0; k < kSamples; ++k) {
    ekf.update(imu.sample(k));
    sum_sq += std::pow(tiltError(imu.attitude(k), ekf.q_nb()), 2);
  }
  return std::sqrt(sum_sq / kSamples);
}

TEST(AttitudeEkfTest, ACalibratedGyroPriorKeepsAStrafingChassisLevel) {
  // The accelerometer reads our acceleration on top of gravity. With the raw turn-on bias
  // prior (1 deg/s) the filter turns that apparent tilt into a gyro bias and drifts; with the
  // prior of a boot-calibrated gyro (0.001 rad/s, the default config's) it stays within about
  // a degree (measured 0.97-1.30 deg, against 5.6-6.1 deg; the loop's own_strafe_spin: 1.4 / 6.1).
  for (uint64_t seed : SEEDS) {
    const double calibrated = strafeTiltRms(0.001, seed), raw = strafeTiltRms(0.0174533, seed);
    std::cout << "seed " << seed << ": strafe tilt RMS " << calibrated / kDeg << " deg (raw prior "
              << raw / kDeg << " deg)\n";
    EXPECT_LT(calibrated, 1.5 * kDeg) << "seed " << seed;
    EXPECT_GT(raw, 3.0 * calibrated) << "seed " << seed;
  }
}

TEST(AttitudeEkfTest, DropsNonIncreasingStampsAndSurvivesGaps) {
  AttitudeEkf ekf;
  SyntheticImu imu([](double) { return zyx(0.0, 0.1, 0.05); }, noLinearAccel, 3);
  run(ekf, imu, 0, 2'000, 0);
  ImuSample stale = imu.sample(1'999);
  EXPECT_FALSE(ekf.update(stale));  // same stamp as the last one
  stale.t_ns -= 10 * kImuPeriodNs;
  EXPECT_FALSE(ekf.update(stale));  // older
  EXPECT_EQ(ekf.droppedSampleCount(), 2);
  // A 0.5 s gap: not integrated, the filter keeps going.
  const RunStats after_gap = run(ekf, imu, 2'500, 2'000, 500);
  EXPECT_EQ(ekf.gapCount(), 1);
  EXPECT_LT(after_gap.max_tilt_error, 0.5 * kDeg);
}

TEST(AttitudeEkfTest, RejectsBadParameters) {
  AttitudeEkfParams params;
  params.gyro_noise_density = 0.0;
  EXPECT_THROW(AttitudeEkf{params}, std::invalid_argument);
  params = {};
  params.max_dt_s = -1.0;
  EXPECT_THROW(AttitudeEkf{params}, std::invalid_argument);
}

struct FinalState {
  Eigen::Quaterniond q_nb;
  Eigen::Vector3d gyro_bias;
};

FinalState swingRun(uint64_t seed) {
  AttitudeEkf ekf;
  SyntheticImu imu(swingingGimbal, noLinearAccel, seed);
  run(ekf, imu, 0, 3'000, 0);
  return {ekf.q_nb(), ekf.gyroBias()};
}

TEST(AttitudeEkfTest, IsDeterministic) {
  const FinalState a = swingRun(9);
  const FinalState other = swingRun(10);  // a run in between must change nothing
  const FinalState b = swingRun(9);
  EXPECT_EQ(a.q_nb.coeffs(), b.q_nb.coeffs());
  EXPECT_EQ(a.gyro_bias, b.gyro_bias);

  // Pinned to this seed's result, so that a dependence on anything but the inputs (process
  // start, addresses, uninitialised state) fails across processes too. The tolerance allows
  // for another compiler's rounding; the seed below moves the result by ~2e-2. Regenerate
  // after an intended change of the EKF or of SyntheticImu from the values printed on failure.
  const Eigen::Vector4d golden_q(0.084436296325759552, -0.12880749612050016, -0.32624888334203633,
                                 0.93265256495869375);  // x, y, z, w
  const Eigen::Vector3d golden_bias(0.00073823538019553343, -0.00032203135111650536,
                                    0.0069139277271610834);  // rad/s
  EXPECT_LT((a.q_nb.coeffs() - golden_q).cwiseAbs().maxCoeff(), 1e-10)
      << std::setprecision(17) << "q_nb (x, y, z, w): " << a.q_nb.coeffs().transpose();
  EXPECT_LT((a.gyro_bias - golden_bias).cwiseAbs().maxCoeff(), 1e-10)
      << std::setprecision(17) << "gyro bias: " << a.gyro_bias.transpose();

  // Another seed gives other noise and another bias: the comparisons above are not vacuous.
  // (Measured: 0.019 rad/s and 0.028 rad.)
  EXPECT_GT((a.gyro_bias - other.gyro_bias).norm(), 1e-3);
  EXPECT_GT(a.q_nb.angularDistance(other.q_nb), 1e-3);
}

}  // namespace
}  // namespace tracker
