#include "tracker/control/ballistics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>

namespace {

using tracker::Ballistics;
using tracker::BallisticsParams;
using tracker::BallisticStatus;

struct Approach {
  double distance = std::numeric_limits<double>::infinity();  // m, closest approach
  double time = 0.0;                                          // s, when it happens
};

// Independent check: a 3D explicit RK4 of a = g - k|v|v with a 50x finer step than the
// solver's, written here from scratch, and the closest approach of its polyline to the target.
Approach flyIndependently(const BallisticsParams& p, double yaw, double pitch,
                          const Eigen::Vector3d& target) {
  const Eigen::Matrix3d c_bn = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()))
                                   .toRotationMatrix();
  Eigen::Vector3d pos = c_bn * p.muzzle_offset_b;
  Eigen::Vector3d vel = p.muzzle_speed * (c_bn * Eigen::Vector3d::UnitX());
  auto acc = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d {
    return Eigen::Vector3d(0, 0, -p.gravity) - p.drag_coefficient * v.norm() * v;
  };
  const double h = 2e-5;
  Approach best;
  for (double t = 0.0; t < 3.0; t += h) {
    const Eigen::Vector3d k1v = acc(vel), k1p = vel;
    const Eigen::Vector3d k2v = acc(vel + 0.5 * h * k1v), k2p = vel + 0.5 * h * k1v;
    const Eigen::Vector3d k3v = acc(vel + 0.5 * h * k2v), k3p = vel + 0.5 * h * k2v;
    const Eigen::Vector3d k4v = acc(vel + h * k3v), k4p = vel + h * k3v;
    const Eigen::Vector3d next = pos + h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
    // Closest point of segment [pos, next] to the target.
    const Eigen::Vector3d seg = next - pos;
    const double u = std::clamp((target - pos).dot(seg) / seg.squaredNorm(), 0.0, 1.0);
    const double d = (pos + u * seg - target).norm();
    if (d < best.distance) best = {d, t + u * h};
    vel += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    pos = next;
    if (d > best.distance + 1.0) break;  // moving away
  }
  return best;
}

void expectHits(const BallisticsParams& params) {
  const Ballistics ballistics(params);
  double worst_miss = 0.0;
  for (double range : {1.0, 2.0, 4.0, 7.0, 10.0}) {
    for (double height : {-0.4, 0.0, 0.3, 0.6}) {
      for (double bearing : {-2.5, 0.0, 0.7}) {
        const Eigen::Vector3d target(range * std::cos(bearing), range * std::sin(bearing), height);
        const auto sol = ballistics.solve(target);
        ASSERT_TRUE(sol.ok()) << "range " << range << " height " << height << ": "
                              << tracker::toString(sol.status);
        const Approach a = flyIndependently(params, sol.yaw, sol.pitch, target);
        EXPECT_LT(a.distance, 1e-3) << "range " << range << " height " << height;
        worst_miss = std::max(worst_miss, a.distance);
        EXPECT_NEAR(a.time, sol.flight_time, 1e-4) << "range " << range << " height " << height;
      }
    }
  }
  std::cout << "worst miss over 60 targets: " << worst_miss * 1e3 << " mm\n";
}

TEST(Ballistics, PitchSolutionLandsWithinOneMillimetreDefaultMuzzle) {
  expectHits(BallisticsParams{});
}

TEST(Ballistics, PitchSolutionLandsWithinOneMillimetreOffsetMuzzleAndFasterShot) {
  BallisticsParams p;
  p.muzzle_offset_b = Eigen::Vector3d(0.12, 0.03, 0.05);  // lateral and vertical offsets too
  p.muzzle_speed = 28.0;
  expectHits(p);
}

TEST(Ballistics, DragMakesThePitchHigherThanInVacuum) {
  BallisticsParams p;
  p.muzzle_offset_b.setZero();
  const Eigen::Vector3d target(8.0, 0.0, 0.0);
  const auto with_drag = Ballistics(p).solve(target);
  p.drag_coefficient = 0.0;
  const auto vacuum = Ballistics(p).solve(target);
  ASSERT_TRUE(with_drag.ok() && vacuum.ok());
  // Vacuum closed form: sin(2 theta) = g R / v^2.
  const double expected = 0.5 * std::asin(9.81 * 8.0 / (23.0 * 23.0));
  EXPECT_NEAR(vacuum.pitch, expected, 1e-6);
  EXPECT_NEAR(vacuum.flight_time, 8.0 / (23.0 * std::cos(expected)), 1e-6);
  EXPECT_GT(with_drag.pitch, vacuum.pitch + 0.005);
  EXPECT_GT(with_drag.flight_time, vacuum.flight_time);
}

TEST(Ballistics, WarmStartGivesTheSameAnswer) {
  const Ballistics b;
  const auto cold = b.solve({5.0, 1.0, 0.4});
  const auto near = b.solve({5.1, 1.0, 0.45});
  const auto warm = b.solve({5.0, 1.0, 0.4}, &near);
  ASSERT_TRUE(cold.ok() && warm.ok());
  EXPECT_NEAR(cold.pitch, warm.pitch, 5e-6);
  EXPECT_NEAR(cold.yaw, warm.yaw, 1e-6);
}

TEST(Ballistics, PropagateMatchesTheSolution) {
  const Ballistics b;
  const Eigen::Vector3d target(6.0, -2.0, 0.5);
  const auto sol = b.solve(target);
  ASSERT_TRUE(sol.ok());
  const auto end = b.propagate(b.launchState(sol.yaw, sol.pitch), sol.flight_time);
  EXPECT_LT((end.position - target).norm(), 1e-4);
}

TEST(Ballistics, UnreachableTargetsAreReported) {
  const Ballistics b;
  EXPECT_EQ(b.solve({30.0, 0.0, 0.0}).status, BallisticStatus::OutOfRange);  // > max_range
  EXPECT_EQ(b.solve({2.0, 0.0, 10.0}).status, BallisticStatus::TooSteep);    // above max pitch
  EXPECT_EQ(b.solve({1.0, 0.0, -5.0}).status, BallisticStatus::TooSteep);    // below min pitch
  EXPECT_EQ(b.solve({0.15, 0.0, 3.0}).status, BallisticStatus::TooSteep);    // straight up
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(b.solve({nan, 0.0, 0.0}).status, BallisticStatus::InvalidTarget);

  BallisticsParams slow;
  slow.muzzle_speed = 8.0;  // vacuum max range ~6.5 m; drag makes it shorter
  EXPECT_EQ(Ballistics(slow).solve({7.5, 0.0, 0.0}).status, BallisticStatus::TooSteep);
  EXPECT_EQ(Ballistics(slow).solve({15.0, 0.0, 0.0}).status, BallisticStatus::OutOfRange);  // > 3 s
  BallisticsParams short_flight;
  short_flight.max_flight_time = 0.2;
  EXPECT_EQ(Ballistics(short_flight).solve({10.0, 0.0, 0.0}).status, BallisticStatus::OutOfRange);
}

TEST(Ballistics, RejectsNonPhysicalParams) {
  BallisticsParams p;
  p.muzzle_speed = 0.0;
  EXPECT_THROW(Ballistics{p}, std::invalid_argument);
  p = {};
  p.integration_step = -1e-3;
  EXPECT_THROW(Ballistics{p}, std::invalid_argument);
  p = {};
  p.min_pitch = 0.5;
  p.max_pitch = 0.2;
  EXPECT_THROW(Ballistics{p}, std::invalid_argument);
}

}  // namespace
