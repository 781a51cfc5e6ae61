#include "tracker/control/aim_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <stdexcept>
#include <vector>

#include "tracker/core/angles.hpp"

namespace {

using tracker::AimController;
using tracker::AimParams;
using tracker::AimResult;
using tracker::ArmorType;
using tracker::PredictedArmor;
using tracker::TargetModel;

using tracker::kPi;
using tracker::wrapToPi;
constexpr double kDeg = tracker::kDegToRad;

// A perfectly known robot: centre moving at constant velocity, spinning at a constant rate,
// N armors at radius r, armor i heading yaw0 + rate*t + 2*pi*i/N.
class PerfectRobot : public TargetModel {
 public:
  Eigen::Vector3d center0{5.0, 0.0, 0.1};
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw0 = 0.0, yaw_rate = 0.0, radius = 0.25;
  int armor_count = 4;
  bool yaw_known = true;

  std::vector<PredictedArmor> armorsAt(double t) const override {
    std::vector<PredictedArmor> out;
    const Eigen::Vector3d c = centerAt(t);
    for (int i = 0; i < armor_count; ++i) {
      const double a = yaw0 + yaw_rate * t + 2.0 * kPi * i / armor_count;
      PredictedArmor p;
      p.id = i;
      p.position = c + radius * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      p.velocity = velocity + radius * yaw_rate * Eigen::Vector3d(-std::sin(a), std::cos(a), 0.0);
      p.yaw = wrapToPi(a);
      p.yaw_known = yaw_known;
      out.push_back(p);
    }
    return out;
  }
  Eigen::Vector3d centerAt(double t) const override { return center0 + velocity * t; }
  ArmorType armorType() const override { return ArmorType::Small; }
};

class NoTarget : public TargetModel {
 public:
  std::vector<PredictedArmor> armorsAt(double) const override { return {}; }
  Eigen::Vector3d centerAt(double) const override { return Eigen::Vector3d::Zero(); }
  ArmorType armorType() const override { return ArmorType::Small; }
};

// Flies the commanded shot (launched at t_frame + latencies) and returns how far it passes
// from where the chosen plate really is at the impact time.
double missDistance(const AimController& aim, const TargetModel& target, const AimResult& r) {
  const auto& b = aim.ballistics();
  const auto end = b.propagate(b.launchState(r.yaw, r.pitch), r.flight_time);
  for (const auto& a : target.armorsAt(r.impact_time))
    if (a.id == r.armor_id) return (end.position - a.position).norm();
  return 1e9;
}

TEST(AimController, StaticRobotAimsAtTheFacingArmorAndHitsIt) {
  PerfectRobot robot;
  robot.yaw0 = 0.0;  // armor 2 heads -x: straight at us
  AimController aim;
  const AimResult r = aim.compute(robot, 1.0, 0.0, 0.0);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.armor_id, 2);
  EXPECT_NEAR(r.facing_angle, 0.0, 1e-9);
  EXPECT_NEAR((r.aim_point - Eigen::Vector3d(4.75, 0.0, 0.1)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(r.yaw, 0.0, 1e-9);
  EXPECT_GT(r.pitch, 0.0);  // gravity: aim above a plate at barrel height
  EXPECT_LT(missDistance(aim, robot, r), 1e-3);
  EXPECT_NEAR(r.impact_time - 1.0 - 0.004, r.flight_time, 1e-4);  // compute + command latency
  EXPECT_NEAR(r.yaw_rate_ff, 0.0, 1e-6);
  EXPECT_NEAR(r.pitch_rate_ff, 0.0, 1e-6);
}

TEST(AimController, SpinningRobotChoosesTheArmorFacingUsAtImpact) {
  PerfectRobot robot;
  robot.yaw_rate = 5.0;
  robot.velocity = Eigen::Vector3d(0.0, 0.8, 0.0);
  AimController aim;
  std::vector<int> ids;
  double worst_miss = 0.0;
  for (int k = 0; k < 200; ++k) {  // 2 s at 100 Hz
    const double t = k * 0.01;
    const AimResult r = aim.compute(robot, t, 0.0, 0.0);
    ASSERT_TRUE(r.valid);
    ids.push_back(r.armor_id);
    // The chosen plate is the best-facing one at impact, or within the hysteresis of it.
    double best = 10.0;
    for (const auto& a : robot.armorsAt(r.impact_time))
      best = std::min(best, tracker::facingAngle(a.position, a.yaw));
    EXPECT_LE(r.facing_angle, best + aim.params().switch_hysteresis + 1e-9) << "t " << t;
    EXPECT_LT(r.facing_angle, 45.0 * kDeg + aim.params().switch_hysteresis) << "t " << t;
    // The projectile meets the moving, spinning plate.
    EXPECT_LT(missDistance(aim, robot, r), 1e-3) << "t " << t;
    worst_miss = std::max(worst_miss, missDistance(aim, robot, r));
  }
  // 5 rad/s for 2 s turns 10 rad: about 10 / (pi/2) = 6.4 plate changes, each to the next
  // plate in the spin direction, and no dithering back.
  int switches = 0;
  for (size_t k = 1; k < ids.size(); ++k) {
    if (ids[k] == ids[k - 1]) continue;
    ++switches;
    EXPECT_EQ(ids[k], (ids[k - 1] + 3) % 4) << "frame " << k;  // spinning +z: next is id - 1
  }
  std::cout << "spinning 5 rad/s: " << switches << " plate switches in 2 s, worst miss "
            << worst_miss * 1e3 << " mm\n";
  EXPECT_GE(switches, 6);
  EXPECT_LE(switches, 7);
}

TEST(AimController, HysteresisKeepsThePreviousArmorUntilAnotherIsClearlyBetter) {
  PerfectRobot robot;
  AimController aim;  // hysteresis 0.17 rad (~10 deg)
  // We look along +x, so a plate faces us when its heading is ~180 deg. Armor i heads yaw0 + 90 i.
  robot.yaw0 = 42.0 * kDeg;  // armor 2 ~44 deg off, armor 1 ~50 deg off
  AimResult r = aim.compute(robot, 0.0, 0.0, 0.0);
  EXPECT_EQ(r.armor_id, 2);
  robot.yaw0 = 47.0 * kDeg;  // armor 1 now slightly better (~45 vs ~49 deg): keep armor 2
  r = aim.compute(robot, 0.0, 0.0, 0.0);
  EXPECT_EQ(r.armor_id, 2);
  robot.yaw0 = 56.0 * kDeg;  // armor 1 ~36 deg, armor 2 ~58 deg: clearly better, switch
  r = aim.compute(robot, 0.0, 0.0, 0.0);
  EXPECT_EQ(r.armor_id, 1);
  aim.reset();
  robot.yaw0 = 47.0 * kDeg;
  r = aim.compute(robot, 0.0, 0.0, 0.0);
  EXPECT_EQ(r.armor_id, 1);  // no history: simply the best-facing one
}

TEST(AimController, FiresOnlyWhenTheGimbalPointsInsideThePlate) {
  PerfectRobot robot;  // armor 2 faces us at 4.75 m
  AimController aim;
  const AimResult exact = aim.compute(robot, 0.0, 0.0, 0.0);
  ASSERT_TRUE(exact.valid);
  const double range = exact.distance;
  auto fireAt = [&](double lateral_m, double vertical_m) {
    AimController a;
    return a.compute(robot, 0.0, exact.yaw + lateral_m / range, exact.pitch + vertical_m / range);
  };
  // Window: half width 0.07 - margin 0.02 = 0.05 m; half height 0.0625 - 0.02 = 0.0425 m.
  EXPECT_TRUE(fireAt(0.0, 0.0).fire);
  EXPECT_TRUE(fireAt(0.04, 0.0).fire);
  EXPECT_TRUE(fireAt(-0.04, 0.03).fire);
  EXPECT_FALSE(fireAt(0.06, 0.0).fire);  // inside the plate but inside the margin
  EXPECT_FALSE(fireAt(0.08, 0.0).fire);  // off by more than the half plate
  EXPECT_FALSE(fireAt(-0.10, 0.0).fire);
  EXPECT_FALSE(fireAt(0.0, 0.07).fire);
  EXPECT_FALSE(fireAt(0.0, -0.07).fire);
  const AimResult off = fireAt(0.08, -0.05);
  EXPECT_NEAR(off.lateral_error, 0.08, 1e-3);
  EXPECT_NEAR(off.vertical_error, -0.05, 1e-3);
}

// The shot leaves compute + command latency + shot_delay (14 ms) after the decision: a barrel
// slewing at 3 rad/s turns 42 mrad by then, 0.2 m at the plate. It fires only when the barrel
// is on the plate both now and then.
TEST(AimController, FiresOnlyWhenTheBarrelIsOnThePlateNowAndWhenTheShotLeaves) {
  PerfectRobot robot;  // still: the direction the shot needs does not move
  AimController aim;
  const AimResult exact = aim.compute(robot, 0.0, 0.0, 0.0);
  ASSERT_TRUE(exact.valid);
  const AimParams& p = aim.params();
  const double to_exit = p.compute_latency + p.command_latency + p.shot_delay;
  ASSERT_DOUBLE_EQ(to_exit, 0.014);
  const double offset = 0.2 / exact.distance;  // rad: 0.2 m at the plate
  auto fireFrom = [&](double yaw, double yaw_rate, double pitch, double pitch_rate) {
    AimController a;
    return a.compute(robot, 0.0, {exact.yaw + yaw, exact.pitch + pitch, yaw_rate, pitch_rate});
  };
  // Passing through: on the plate now, 0.2 m past it when the shot leaves.
  const AimResult passing = fireFrom(0.0, offset / to_exit, 0.0, 0.0);
  EXPECT_FALSE(passing.fire);
  EXPECT_NEAR(passing.lateral_error, 0.0, 1e-6);
  EXPECT_NEAR(passing.exit_lateral_error, 0.2, 2e-3);
  const AimResult passing_down = fireFrom(0.0, 0.0, 0.0, -offset / to_exit);
  EXPECT_FALSE(passing_down.fire);
  EXPECT_NEAR(passing_down.exit_vertical_error, -0.2, 2e-3);
  // Arriving: 0.2 m off now, on the plate when the shot leaves if it does not brake first.
  const AimResult arriving = fireFrom(offset, -offset / to_exit, 0.0, 0.0);
  EXPECT_FALSE(arriving.fire);
  EXPECT_NEAR(arriving.lateral_error, 0.2, 2e-3);
  EXPECT_NEAR(arriving.exit_lateral_error, 0.0, 1e-3);
  // Drifting: 2 cm off and 2 cm further by then; both inside the 5 cm window.
  const AimResult drifting =
      fireFrom(0.02 / exact.distance, 0.02 / exact.distance / to_exit, 0.0, 0.0);
  EXPECT_TRUE(drifting.fire);
  EXPECT_NEAR(drifting.exit_lateral_error, 0.04, 1e-3);
}

TEST(AimController, ABarrelTurningWithACrossingTargetKeepsFiring) {
  PerfectRobot crossing;  // 1 m/s across at 5 m: the needed yaw turns 0.2 rad/s
  crossing.armor_count = 1;
  crossing.radius = 0.0;
  crossing.yaw_known = false;
  crossing.velocity = Eigen::Vector3d(0.0, 1.0, 0.0);
  AimController aim;
  const AimResult r = aim.compute(crossing, 0.0, 0.0, 0.0);
  ASSERT_TRUE(r.valid);
  const AimParams& p = aim.params();
  // Turning with it: 4 mm ahead at exit (the solution is for a shot leaving after the two
  // latencies). Standing still: 0.2 rad/s x 10 ms behind it.
  const AimResult turning =
      AimController().compute(crossing, 0.0, {r.yaw, r.pitch, r.yaw_rate_ff, r.pitch_rate_ff});
  EXPECT_TRUE(turning.fire);
  EXPECT_NEAR(turning.exit_lateral_error,
              r.yaw_rate_ff * (p.compute_latency + p.command_latency) * r.distance, 1e-3);
  const AimResult still = AimController().compute(crossing, 0.0, r.yaw, r.pitch);
  EXPECT_NEAR(still.exit_lateral_error, -r.yaw_rate_ff * p.shot_delay * r.distance, 1e-3);
}

TEST(AimController, NoFireAtAPlateTurnedTooFarAway) {
  PerfectRobot balance;
  balance.armor_count = 2;
  balance.yaw0 = kPi / 2 + 20.0 * kDeg;  // both plates about 70 deg off
  AimController aim;
  const AimResult r = aim.compute(balance, 0.0, 0.0, 0.0);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.facing_angle, 70.0 * kDeg,
              4.0 * kDeg);  // plus the plate's offset from the centre line
  const AimResult aimed = aim.compute(balance, 0.0, r.yaw, r.pitch);
  EXPECT_FALSE(aimed.fire);
  EXPECT_LT(std::abs(aimed.lateral_error), 1e-6);
}

TEST(AimController, UnknownFacingUsesTheSingleArmor) {
  PerfectRobot single;
  single.armor_count = 1;
  single.radius = 0.0;
  single.yaw_known = false;
  single.center0 = Eigen::Vector3d(3.0, -2.0, 0.3);
  AimController aim;
  const AimResult r = aim.compute(single, 0.0, 0.0, 0.0);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.armor_id, 0);
  EXPECT_EQ(r.facing_angle, 0.0);
  EXPECT_LT(missDistance(aim, single, r), 1e-3);
  EXPECT_TRUE(AimController().compute(single, 0.0, r.yaw, r.pitch).fire);
}

TEST(AimController, FeedForwardFollowsACrossingTarget) {
  PerfectRobot crossing;
  crossing.armor_count = 1;
  crossing.radius = 0.0;
  crossing.yaw_known = false;
  crossing.center0 = Eigen::Vector3d(5.0, 0.0, 0.0);
  crossing.velocity = Eigen::Vector3d(0.0, 1.0, 0.0);
  AimController aim;
  const AimResult r0 = aim.compute(crossing, 0.0, 0.0, 0.0);
  const AimResult r1 = aim.compute(crossing, 0.05, 0.0, 0.0);
  ASSERT_TRUE(r0.valid && r1.valid);
  // About v / range = 0.2 rad/s; checked against the solutions 50 ms apart.
  EXPECT_NEAR(r0.yaw_rate_ff, (r1.yaw - r0.yaw) / 0.05, 0.005);
  EXPECT_NEAR(r0.yaw_rate_ff, 0.2, 0.01);
  // Leading the target: aim where it will be, not where it is.
  EXPECT_NEAR(std::atan2(r0.aim_point.y(), r0.aim_point.x()), std::atan2(1.0 * r0.impact_time, 5.0),
              1e-9);
  EXPECT_LT(missDistance(aim, crossing, r0), 1e-3);
}

TEST(AimController, YawIsUnwrappedNearTheGimbal) {
  PerfectRobot behind;
  behind.center0 = Eigen::Vector3d(-5.0, -0.01, 0.1);  // atan2 just below -pi
  AimController aim;
  const AimResult r = aim.compute(behind, 0.0, 3.1, 0.0);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.yaw, 3.1, 0.1);  // not -3.14...: the short way from the gimbal
  const AimResult multi_turn = aim.compute(behind, 0.0, 3.1 + 4 * kPi, 0.0);
  EXPECT_NEAR(multi_turn.yaw, r.yaw + 4 * kPi, 1e-9);
}

TEST(AimController, NoTargetOrUnreachableGivesNoShot) {
  AimController aim;
  const AimResult none = aim.compute(NoTarget{}, 0.0, 0.0, 0.0);
  EXPECT_FALSE(none.valid);
  EXPECT_FALSE(none.fire);
  PerfectRobot far;
  far.center0 = Eigen::Vector3d(30.0, 0.0, 0.0);
  const AimResult unreachable = aim.compute(far, 0.0, 0.0, 0.0);
  EXPECT_FALSE(unreachable.valid);
  EXPECT_FALSE(unreachable.fire);
  EXPECT_EQ(unreachable.ballistic_status, tracker::BallisticStatus::OutOfRange);
}

TEST(AimController, RejectsBadParams) {
  AimParams p;
  p.compute_latency = -0.001;
  EXPECT_THROW(AimController{p}, std::invalid_argument);
  p = {};
  p.shot_delay = -0.001;
  EXPECT_THROW(AimController{p}, std::invalid_argument);
  p = {};
  p.max_facing_angle = 2.0;
  EXPECT_THROW(AimController{p}, std::invalid_argument);
}

}  // namespace
