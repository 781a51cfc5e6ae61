// Pose history: slerp lookups against analytic attitudes, clock-offset sign, range limits.
#include "tracker/estimation/pose_history.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tracker/core/angles.hpp"

namespace tracker {
namespace {

constexpr int64_t kPeriodNs = 1'000'000;  // 1 kHz IMU

Eigen::Quaterniond zyx(double yaw, double pitch, double roll) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

// Peak body rate ~10 rad/s about a changing axis; |d omega/dt| up to ~350 rad/s^2.
Eigen::Quaterniond swinging(double t) {
  return zyx(1.2 * std::sin(2 * kPi * 1.3 * t), 0.4 * std::sin(2 * kPi * 2.5 * t + 0.5),
             0.3 * std::sin(2 * kPi * 4.0 * t + 1.0));
}

// 10 rad/s about a fixed axis: slerp between samples is exact for it.
Eigen::Quaterniond constantSpin(double t) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(10.0 * t, Eigen::Vector3d(1, 2, 3).normalized()));
}

template <typename Attitude>
PoseHistory filledHistory(Attitude attitude, int64_t first_ns, int count,
                          PoseHistoryParams params = {}) {
  PoseHistory history(params);
  for (int k = 0; k < count; ++k) {
    const int64_t t_ns = first_ns + k * kPeriodNs;
    EXPECT_TRUE(history.push(t_ns, attitude(1e-9 * t_ns)));
  }
  return history;
}

template <typename Attitude>
double maxErrorAtRandomTimes(const PoseHistory& history, Attitude attitude, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int64_t> when(history.oldestNs(), history.newestNs());
  double max_error = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const int64_t t_ns = when(rng);
    const auto q = history.atImuTime(t_ns);
    EXPECT_TRUE(q.has_value()) << t_ns;
    if (q) max_error = std::max(max_error, q->angularDistance(attitude(1e-9 * t_ns)));
  }
  return max_error;
}

TEST(PoseHistoryTest, SlerpIsExactForConstantRateRotation) {
  const PoseHistory history = filledHistory(constantSpin, 0, 900);
  EXPECT_LT(maxErrorAtRandomTimes(history, constantSpin, 1), 1e-9);
}

TEST(PoseHistoryTest, SlerpTracksTenRadPerSecondSwing) {
  // Interpolation error bound: |d omega/dt|max * dt^2 / 8 ~ 350 * 1e-6 / 8 = 4.4e-5 rad.
  const PoseHistory history = filledHistory(swinging, 2'000'000'000, 900);
  EXPECT_LT(maxErrorAtRandomTimes(history, swinging, 2), 1e-4);
}

TEST(PoseHistoryTest, ExactStampReturnsTheStoredSample) {
  const PoseHistory history = filledHistory(swinging, 0, 10);
  const auto q = history.atImuTime(4 * kPeriodNs);
  ASSERT_TRUE(q.has_value());
  EXPECT_LT(q->angularDistance(swinging(4e-3)), 1e-12);
}

TEST(PoseHistoryTest, CameraClockOffsetIsSubtracted) {
  // Camera clock runs 3.5 ms ahead of the IMU clock: a frame stamped t_cam happened at
  // IMU time t_cam - 3.5 ms.
  PoseHistoryParams params;
  params.camera_clock_offset_ns = 3'500'000;
  const PoseHistory history = filledHistory(constantSpin, 0, 500, params);
  const int64_t t_camera_ns = 200'123'456;
  const auto q = history.at(t_camera_ns);
  ASSERT_TRUE(q.has_value());
  EXPECT_LT(q->angularDistance(constantSpin(1e-9 * (t_camera_ns - 3'500'000))), 1e-9);
  // The wrong sign would be 7 ms * 10 rad/s = 0.07 rad away.
  EXPECT_GT(q->angularDistance(constantSpin(1e-9 * (t_camera_ns + 3'500'000))), 0.06);
}

TEST(PoseHistoryTest, OutOfRangeQueriesFail) {
  PoseHistory empty;
  EXPECT_FALSE(empty.atImuTime(0).has_value());
  EXPECT_THROW(empty.newestNs(), std::logic_error);

  const PoseHistory history = filledHistory(swinging, 1'000'000'000, 100);
  EXPECT_FALSE(history.atImuTime(history.oldestNs() - 1).has_value());
  EXPECT_FALSE(history.atImuTime(history.newestNs() + 1).has_value());
  EXPECT_TRUE(history.atImuTime(history.oldestNs()).has_value());
  EXPECT_TRUE(history.atImuTime(history.newestNs()).has_value());
}

TEST(PoseHistoryTest, ExtrapolatesAtConstantRateWithinTolerance) {
  PoseHistoryParams params;
  params.max_extrapolation_ns = 2'000'000;
  const PoseHistory history = filledHistory(constantSpin, 0, 100, params);
  const auto ahead = history.atImuTime(history.newestNs() + 1'500'000);
  ASSERT_TRUE(ahead.has_value());
  EXPECT_LT(ahead->angularDistance(constantSpin(1e-9 * (history.newestNs() + 1'500'000))), 1e-9);
  const auto behind = history.atImuTime(history.oldestNs() - 1'500'000);
  ASSERT_TRUE(behind.has_value());
  EXPECT_LT(behind->angularDistance(constantSpin(-1.5e-3)), 1e-9);
  EXPECT_FALSE(history.atImuTime(history.newestNs() + 2'000'001).has_value());
}

TEST(PoseHistoryTest, CapacityDropsOldSamples) {
  PoseHistoryParams params;
  params.capacity_s = 0.5;
  const PoseHistory history = filledHistory(swinging, 0, 2000, params);
  EXPECT_EQ(history.newestNs() - history.oldestNs(), 500 * kPeriodNs);
  EXPECT_TRUE(history.atImuTime(history.newestNs() - 400'000'000).has_value());
  EXPECT_FALSE(history.atImuTime(history.newestNs() - 600'000'000).has_value());
}

TEST(PoseHistoryTest, RejectsNonIncreasingStamps) {
  PoseHistory history;
  EXPECT_TRUE(history.push(10, Eigen::Quaterniond::Identity()));
  EXPECT_FALSE(history.push(10, Eigen::Quaterniond::Identity()));
  EXPECT_FALSE(history.push(5, Eigen::Quaterniond::Identity()));
  EXPECT_EQ(history.size(), 1u);
}

TEST(PoseHistoryTest, RejectsBadParameters) {
  PoseHistoryParams params;
  params.capacity_s = 0.0;
  EXPECT_THROW(PoseHistory{params}, std::invalid_argument);
  params = {};
  params.max_extrapolation_ns = -1;
  EXPECT_THROW(PoseHistory{params}, std::invalid_argument);
}

}  // namespace
}  // namespace tracker
