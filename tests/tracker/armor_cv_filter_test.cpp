// armor_cv filter: Monte Carlo consistency (NEES/NIS) on the seed's own model, and the
// chi-square target-switch reset.
#include "tracker/estimation/armor_cv_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "tracker/estimation/camera_extrinsics.hpp"
#include "tracker/estimation/measurement_noise.hpp"

namespace tracker {
namespace {

using Vector6d = ArmorCvFilter::Vector6d;

// Wilson-Hilferty approximation of the chi-square quantile for `dof` degrees of freedom at
// the standard-normal quantile z (relative error < 1e-3 for dof >= 100).
double chiSquareQuantile(double dof, double z) {
  const double c = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - c + z * std::sqrt(c), 3);
}
constexpr double kZ975 = 1.959964;  // two-sided 95 %

// The camera sits at the n origin, the gimbal yawed and pitched a little, camera offset in b.
struct Sensor {
  CameraExtrinsics extrinsics{
      cameraExtrinsicsFromDegrees(0.3, -0.5, 0.4, Eigen::Vector3d(0.1, 0.0, 0.05))};
  Eigen::Quaterniond q_nb{Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitY())};
  MeasurementNoiseParams noise;

  // A measurement of the n-frame point drawn from the seed's noise model, R_k from eq. (21).
  ArmorMeasurement measure(double t, const Eigen::Vector3d& r_n, std::mt19937_64& rng) const {
    const Eigen::Vector3d r_c = extrinsics.bodyToCamera(q_nb.conjugate() * r_n);
    ArmorMeasurement m;
    m.t = t;
    m.covariance = measurementCovarianceNav(r_c, extrinsics.C_cb(), q_nb, noise);
    std::normal_distribution<double> unit(0.0, 1.0);
    const Eigen::Vector3d w(unit(rng), unit(rng), unit(rng));
    m.position = r_n + Eigen::LLT<Eigen::Matrix3d>(m.covariance).matrixL() * w;
    return m;
  }
};

Eigen::Vector3d positionOf(const Vector6d& x) { return Eigen::Vector3d(x(0), x(2), x(4)); }

// Truth follows the filter's own process model: x+ = F x + Gamma w, w ~ N(0, diag(sigma^2)).
class ConstantVelocityTruth {
 public:
  ConstantVelocityTruth(const ArmorCvFilterParams& params, std::mt19937_64& rng)
      : params_(params), rng_(rng) {
    std::normal_distribution<double> velocity(0.0, params.initial_velocity_std);
    x_ << 6.0, velocity(rng_), 1.0, velocity(rng_), 0.3, velocity(rng_);
  }
  void step(double dt) {
    std::normal_distribution<double> unit(0.0, 1.0);
    const Eigen::Vector3d w(params_.accel_noise_x * unit(rng_), params_.accel_noise_y * unit(rng_),
                            params_.accel_noise_z * unit(rng_));
    x_ = ArmorCvFilter::transition(dt) * x_ + ArmorCvFilter::noiseGain(dt) * w;
  }
  const Vector6d& state() const { return x_; }

 private:
  ArmorCvFilterParams params_;
  std::mt19937_64& rng_;
  Vector6d x_;
};

ArmorCvFilterParams testParams() {
  ArmorCvFilterParams params;
  params.accel_noise_x = 1.5;
  params.accel_noise_y = 1.5;
  params.accel_noise_z = 0.5;
  params.initial_velocity_std = 1.0;
  return params;
}

TEST(ArmorCvFilterTest, ModelMatricesFollowTheSeed) {
  const double dt = 0.01;
  const ArmorCvFilter::Matrix6d F = ArmorCvFilter::transition(dt);
  EXPECT_EQ(F(0, 1), dt);
  EXPECT_EQ(F(2, 3), dt);
  EXPECT_EQ(F(4, 5), dt);
  EXPECT_EQ((F - ArmorCvFilter::Matrix6d::Identity()).cwiseAbs().sum(), 3 * dt);
  ArmorCvFilterParams params;
  params.accel_noise_y = 2.0;
  const ArmorCvFilter::Matrix6d Q = ArmorCvFilter(params).processNoise(dt);
  // Piecewise-constant white acceleration: sigma^2 [dt^4/4, dt^3/2; dt^3/2, dt^2] per axis.
  EXPECT_NEAR(Q(2, 2), 4.0 * std::pow(dt, 4) / 4.0, 1e-20);
  EXPECT_NEAR(Q(2, 3), 4.0 * std::pow(dt, 3) / 2.0, 1e-20);
  EXPECT_NEAR(Q(3, 3), 4.0 * dt * dt, 1e-20);
  EXPECT_EQ(Q(0, 2), 0.0);
  const Eigen::Matrix<double, 3, 6> H = ArmorCvFilter::observation();
  EXPECT_EQ(H * ArmorCvFilter::positionToState(), Eigen::Matrix3d::Identity());
}

struct MonteCarloStats {
  double nees_mean = 0.0;  // over runs and frames kSkip..kFrames-1
  double nis_mean = 0.0;
  std::vector<double> nees_per_step;  // averaged over the runs
  int resets = 0;
  int samples = 0;
};

constexpr int kRuns = 100, kFrames = 200, kSkip = 20;

MonteCarloStats runMonteCarlo(const ArmorCvFilterParams& params) {
  const Sensor sensor;
  constexpr double kDt = 0.01;  // 100 Hz camera
  MonteCarloStats stats;
  stats.nees_per_step.assign(kFrames, 0.0);
  for (int run = 0; run < kRuns; ++run) {
    std::mt19937_64 rng(1000 + run);
    ConstantVelocityTruth truth(params, rng);
    ArmorCvFilter filter(params);
    for (int k = 0; k < kFrames; ++k) {
      if (k > 0) truth.step(kDt);
      const double t = k * kDt;
      filter.update(t, {sensor.measure(t, positionOf(truth.state()), rng)});
      stats.resets += filter.lastUpdateReset() ? 1 : 0;
      const Vector6d error = truth.state() - filter.state();
      const double nees = error.dot(filter.covariance().ldlt().solve(error));
      stats.nees_per_step[k] += nees / kRuns;
      if (k < kSkip) continue;  // P0 is only a prior: let it wash out
      stats.nees_mean += nees;
      stats.nis_mean += filter.lastChiSquare();
      ++stats.samples;
    }
  }
  stats.nees_mean /= stats.samples;
  stats.nis_mean /= stats.samples;
  return stats;
}

TEST(ArmorCvFilterTest, MonteCarloNeesAndNisAreConsistent) {
  // Gate off: a (false) switch re-initialises to P0, a prior that is not matched to the
  // truth's grown velocity spread, so it is checked separately below.
  ArmorCvFilterParams params = testParams();
  params.switch_chi2 = 1e12;
  const MonteCarloStats stats = runMonteCarlo(params);
  // Band for the mean of kRuns independent chi2(6) values: chi2(6 kRuns) / kRuns, two-sided
  // 95 %. Averaging each run over time only narrows the statistic's spread: the band is safe.
  const double nees_lo = chiSquareQuantile(6.0 * kRuns, -kZ975) / kRuns;  // 5.34
  const double nees_hi = chiSquareQuantile(6.0 * kRuns, kZ975) / kRuns;   // 6.70
  EXPECT_GT(stats.nees_mean, nees_lo);
  EXPECT_LT(stats.nees_mean, nees_hi);
  const double nis_lo = chiSquareQuantile(3.0 * kRuns, -kZ975) / kRuns;  // 2.54
  const double nis_hi = chiSquareQuantile(3.0 * kRuns, kZ975) / kRuns;   // 3.50
  EXPECT_GT(stats.nis_mean, nis_lo);
  EXPECT_LT(stats.nis_mean, nis_hi);
  // Each step's run average is chi2(600)/100: ~95 % of steps in band (steps are correlated,
  // so the fraction scatters; 80 % is the floor).
  int steps_in_band = 0;
  for (int k = kSkip; k < kFrames; ++k) {
    steps_in_band += (stats.nees_per_step[k] > nees_lo && stats.nees_per_step[k] < nees_hi) ? 1 : 0;
  }
  EXPECT_GE(steps_in_band, static_cast<int>(0.8 * (kFrames - kSkip)));
  EXPECT_EQ(stats.resets, 0);
  std::printf("NEES %.3f in [%.3f, %.3f], NIS %.3f in [%.3f, %.3f], steps in band %d/%d\n",
              stats.nees_mean, nees_lo, nees_hi, stats.nis_mean, nis_lo, nis_hi, steps_in_band,
              kFrames - kSkip);
}

TEST(ArmorCvFilterTest, DefaultGateFalseSwitchRateMatchesItsQuantile) {
  // The default 99.9 % gate on a consistent filter: ~0.1 % of 19'900 frames, Poisson(~20).
  const MonteCarloStats stats = runMonteCarlo(testParams());
  EXPECT_GE(stats.resets, 5);
  EXPECT_LE(stats.resets, 60);
  std::printf("false switches %d of %d frames\n", stats.resets, kRuns * (kFrames - 1));
}

TEST(ArmorCvFilterTest, JumpToAnotherArmorResetsToTheMeasurement) {
  const ArmorCvFilterParams params = testParams();
  const Sensor sensor;
  std::mt19937_64 rng(77);
  ArmorCvFilter filter(params);
  const Eigen::Vector3d velocity(0.5, -1.0, 0.0);
  for (int k = 0; k < 100; ++k) {
    const double t = 0.01 * k;
    filter.update(t, {sensor.measure(t, Eigen::Vector3d(6.0, 1.0, 0.3) + velocity * t, rng)});
    ASSERT_FALSE(filter.lastUpdateReset()) << "frame " << k;
  }
  EXPECT_LT(
      (Eigen::Vector3d(filter.state()(1), filter.state()(3), filter.state()(5)) - velocity).norm(),
      0.3);
  // The detector now reports the neighbouring armor, 0.3 m to the side.
  const double t = 1.0;
  const ArmorMeasurement jumped = sensor.measure(
      t, Eigen::Vector3d(6.0, 1.0, 0.3) + velocity * t + Eigen::Vector3d(0.0, 0.3, 0.0), rng);
  filter.update(t, {jumped});
  EXPECT_TRUE(filter.lastUpdateReset());
  EXPECT_GT(filter.lastChiSquare(), params.switch_chi2);
  EXPECT_EQ(filter.state(), ArmorCvFilter::positionToState() * jumped.position);  // x = G z
  const ArmorCvFilter::Vector6d p0_diagonal =
      (ArmorCvFilter::Vector6d() << 0.01, 1.0, 0.01, 1.0, 0.01, 1.0).finished();
  EXPECT_TRUE(filter.covariance().isApprox(ArmorCvFilter::Matrix6d(p0_diagonal.asDiagonal())));
  // The next frame on the new armor is fused normally.
  filter.update(1.01, {sensor.measure(1.01, jumped.position + velocity * 0.01, rng)});
  EXPECT_FALSE(filter.lastUpdateReset());
}

TEST(ArmorCvFilterTest, FusesTheMeasurementClosestToThePrediction) {
  const ArmorCvFilterParams params = testParams();
  const Sensor sensor;
  std::mt19937_64 rng(5);
  ArmorCvFilter filter(params);
  const Eigen::Vector3d p(5.0, -0.5, 0.2);
  for (int k = 0; k < 50; ++k) filter.update(0.01 * k, {sensor.measure(0.01 * k, p, rng)});
  // Same frame: the tracked armor and another one 0.3 m away, in either order.
  for (bool near_first : {true, false}) {
    ArmorCvFilter copy = filter;
    const ArmorMeasurement near = sensor.measure(0.5, p, rng);
    const ArmorMeasurement far = sensor.measure(0.5, p + Eigen::Vector3d(0.0, 0.3, 0.0), rng);
    copy.update(0.5, near_first ? std::vector<ArmorMeasurement>{near, far}
                                : std::vector<ArmorMeasurement>{far, near});
    EXPECT_FALSE(copy.lastUpdateReset());
    ArmorCvFilter near_only = filter;
    near_only.update(0.5, {near});
    EXPECT_EQ(copy.state(), near_only.state());  // the far one was ignored entirely
  }
}

TEST(ArmorCvFilterTest, PredictsArmorAtConstantVelocity) {
  ArmorCvFilter filter;
  EXPECT_TRUE(filter.armorsAt(0.0).empty());
  EXPECT_THROW(filter.centerAt(0.0), std::logic_error);
  ArmorMeasurement m;
  m.position = Eigen::Vector3d(4.0, 3.0, 0.2);
  m.covariance = Eigen::Matrix3d::Identity() * 1e-4;
  m.type = ArmorType::Large;
  filter.update(2.0, {m});
  ASSERT_TRUE(filter.initialized());
  EXPECT_FALSE(filter.lastUpdateReset());  // first initialisation is not a switch
  const auto armors = filter.armorsAt(2.5);
  ASSERT_EQ(armors.size(), 1u);
  EXPECT_EQ(armors[0].position, m.position);  // zero velocity after initialisation
  EXPECT_FALSE(armors[0].yaw_known);
  EXPECT_NEAR(armors[0].yaw, std::atan2(-3.0, -4.0), 1e-12);  // facing the origin
  EXPECT_EQ(filter.armorType(), ArmorType::Large);
  EXPECT_EQ(filter.name(), "armor_cv");
  // Give it a velocity: a second measurement 0.1 s later, 0.1 m further along x.
  m.position.x() += 0.1;
  filter.update(2.1, {m});
  const Eigen::Vector3d v = filter.armorsAt(2.1)[0].velocity;
  EXPECT_GT(v.x(), 0.5);
  EXPECT_TRUE(filter.centerAt(2.6).isApprox(filter.centerAt(2.1) + 0.5 * v, 1e-12));
  EXPECT_THROW(filter.update(2.0, {}), std::invalid_argument);  // time went backwards
  filter.reset();
  EXPECT_FALSE(filter.initialized());
}

TEST(ArmorCvFilterTest, CoastsWithoutMeasurements) {
  ArmorCvFilter filter(testParams());
  ArmorMeasurement m;
  m.position = Eigen::Vector3d(4.0, 0.0, 0.0);
  m.covariance = Eigen::Matrix3d::Identity() * 1e-4;
  filter.update(0.0, {m});
  const double var_before = filter.covariance()(0, 0);
  filter.update(0.2, {});
  EXPECT_DOUBLE_EQ(filter.time(), 0.2);
  EXPECT_GT(filter.covariance()(0, 0), var_before);  // uncertainty grows while coasting
  EXPECT_FALSE(filter.lastUpdateReset());
}

TEST(ArmorCvFilterTest, RejectsBadParameters) {
  ArmorCvFilterParams params;
  params.accel_noise_z = 0.0;
  EXPECT_THROW(ArmorCvFilter{params}, std::invalid_argument);
  params = {};
  params.switch_chi2 = -1.0;
  EXPECT_THROW(ArmorCvFilter{params}, std::invalid_argument);
}

}  // namespace
}  // namespace tracker
