// makeAimCommand: the relative aim command (DESIGN.md "The aim command and the firmware")
// against hand-computed fields.
#include <gtest/gtest.h>

#include <cmath>

#include "tracker/pipeline/tracker.hpp"

namespace tracker {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-12;

// The gimbal attitude whose barrel (b-frame x) points at n-frame yaw and pitch (pitch up > 0).
Eigen::Quaterniond gimbalAt(double yaw, double pitch) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()));
}

AimResult aimAt(double yaw, double pitch, double yaw_rate_ff, double pitch_rate_ff, bool fire) {
  AimResult aim;
  aim.valid = true;
  aim.ballistic_status = BallisticStatus::Ok;
  aim.yaw = yaw;
  aim.pitch = pitch;
  aim.yaw_rate_ff = yaw_rate_ff;
  aim.pitch_rate_ff = pitch_rate_ff;
  aim.fire = fire;
  return aim;
}

TEST(AimCommand, GimbalAtHelperGivesTheRequestedBarrelAngles) {
  double yaw = 0, pitch = 0;
  barrelAngles(gimbalAt(-2.5, 0.3), yaw, pitch);
  EXPECT_NEAR(yaw, -2.5, kTol);
  EXPECT_NEAR(pitch, 0.3, kTol);
}

// barrelState's rates against finite differences of barrelAngles, for a barrel pitched up and
// turning about all three b-axes (the chassis' spin reaches it through the gimbal's roll too).
TEST(AimCommand, BarrelRatesAreTheAnglesDerivatives) {
  const Eigen::Quaterniond q = gimbalAt(0.7, 0.4);
  const Eigen::Vector3d omega_b(0.3, -1.2, 2.5);
  const double dt = 1e-6;
  const Eigen::Quaterniond later(q * Eigen::AngleAxisd(omega_b.norm() * dt, omega_b.normalized()));
  double yaw0 = 0, pitch0 = 0, yaw1 = 0, pitch1 = 0;
  barrelAngles(q, yaw0, pitch0);
  barrelAngles(later, yaw1, pitch1);
  const BarrelState b = barrelState(q, omega_b);
  EXPECT_NEAR(b.yaw, yaw0, kTol);
  EXPECT_NEAR(b.pitch, pitch0, kTol);
  EXPECT_NEAR(b.yaw_rate, (yaw1 - yaw0) / dt, 1e-5);
  EXPECT_NEAR(b.pitch_rate, (pitch1 - pitch0) / dt, 1e-5);
  // A level barrel turning about b-frame z and y: yaw rate omega_z, pitch rate -omega_y (y left).
  const BarrelState level = barrelState(gimbalAt(0.0, 0.0), Eigen::Vector3d(0.0, 0.5, 2.0));
  EXPECT_NEAR(level.yaw_rate, 2.0, kTol);
  EXPECT_NEAR(level.pitch_rate, -0.5, kTol);
}

TEST(AimCommand, TrackingCommandIsReferencedToTheDecisionTime) {
  // Decision at t = 1.25 s for t + 20 ms; gimbal at yaw 0.3, pitch 0.1.
  const AimResult aim = aimAt(0.35, 0.12, 0.5, -0.2, true);
  const AimCommand cmd = makeAimCommand(&aim, 1.25, 0.02, gimbalAt(0.3, 0.1), TrackState::Tracking);
  EXPECT_EQ(cmd.t_ref_ns, 1'250'000'000);
  EXPECT_NEAR(cmd.yaw_est, 0.3, kTol);
  EXPECT_NEAR(cmd.pitch_est, 0.1, kTol);
  // Targets at t_ref: the decision minus what the feed-forward adds over the lead.
  EXPECT_NEAR(cmd.yaw_target, 0.35 - 0.5 * 0.02, kTol);    // 0.34
  EXPECT_NEAR(cmd.pitch_target, 0.12 + 0.2 * 0.02, kTol);  // 0.124
  EXPECT_DOUBLE_EQ(cmd.yaw_rate_ff, 0.5);
  EXPECT_DOUBLE_EQ(cmd.pitch_rate_ff, -0.2);
  EXPECT_TRUE(cmd.fire);
  EXPECT_EQ(cmd.state, TrackState::Tracking);
}

TEST(AimCommand, TRefRoundsToTheNearestNanosecond) {
  const AimResult aim = aimAt(0.0, 0.0, 0.0, 0.0, false);
  EXPECT_EQ(makeAimCommand(&aim, 0.1234567891, 0.0, gimbalAt(0, 0), TrackState::Tracking).t_ref_ns,
            123'456'789);
  EXPECT_EQ(makeAimCommand(&aim, 0.1234567896, 0.0, gimbalAt(0, 0), TrackState::Tracking).t_ref_ns,
            123'456'790);
  EXPECT_EQ(makeAimCommand(&aim, 7200.0, 0.0, gimbalAt(0, 0), TrackState::Tracking).t_ref_ns,
            7'200'000'000'000);
}

TEST(AimCommand, FiresOnlyWhileTracking) {
  const AimResult aim = aimAt(0.35, 0.12, 0.5, -0.2, true);
  for (TrackState state : {TrackState::Lost, TrackState::Detecting, TrackState::TempLost}) {
    const AimCommand cmd = makeAimCommand(&aim, 1.25, 0.02, gimbalAt(0.3, 0.1), state);
    EXPECT_FALSE(cmd.fire) << toString(state);
    EXPECT_EQ(cmd.state, state);
    // It still aims: only the trigger depends on the state.
    EXPECT_NEAR(cmd.yaw_target, 0.34, kTol) << toString(state);
    EXPECT_NEAR(cmd.pitch_target, 0.124, kTol) << toString(state);
  }
  const AimResult hold_fire = aimAt(0.35, 0.12, 0.5, -0.2, false);
  EXPECT_FALSE(
      makeAimCommand(&hold_fire, 1.25, 0.02, gimbalAt(0.3, 0.1), TrackState::Tracking).fire);
}

TEST(AimCommand, YawTargetTakesTheShortWayAcrossPlusMinusPi) {
  // Gimbal at +3.1 rad, target at -3.1 rad: 0.083 rad counter-clockwise, not 6.2 clockwise.
  const double short_way = 2.0 * kPi - 6.2;  // 0.0831853...
  AimResult aim = aimAt(-3.1, 0.0, 0.0, 0.0, true);
  AimCommand cmd = makeAimCommand(&aim, 2.0, 0.02, gimbalAt(3.1, 0.0), TrackState::Tracking);
  EXPECT_NEAR(cmd.yaw_est, 3.1, kTol);
  EXPECT_NEAR(cmd.yaw_target, 3.1 + short_way, kTol);  // 3.18319: past +pi, continuous
  EXPECT_NEAR(cmd.yaw_target - cmd.yaw_est, short_way, kTol);

  // And the other way round, with feed-forward.
  aim = aimAt(3.1, 0.0, -1.0, 0.0, true);
  cmd = makeAimCommand(&aim, 2.0, 0.02, gimbalAt(-3.1, 0.0), TrackState::Tracking);
  EXPECT_NEAR(cmd.yaw_est, -3.1, kTol);
  EXPECT_NEAR(cmd.yaw_target, -3.1 - short_way + 1.0 * 0.02, kTol);  // -3.16319

  // A decision several turns away from the gimbal yaw reads as the same direction.
  aim = aimAt(0.35 + 4.0 * kPi, 0.12, 0.0, 0.0, true);
  cmd = makeAimCommand(&aim, 2.0, 0.02, gimbalAt(0.3, 0.1), TrackState::Tracking);
  EXPECT_NEAR(cmd.yaw_target, 0.35, 1e-11);
  aim = aimAt(0.25 - 6.0 * kPi, 0.12, 0.0, 0.0, true);
  cmd = makeAimCommand(&aim, 2.0, 0.02, gimbalAt(0.3, 0.1), TrackState::Tracking);
  EXPECT_NEAR(cmd.yaw_target, 0.25, 1e-11);
}

TEST(AimCommand, WithoutAValidDecisionItHoldsTheGimbal) {
  const AimCommand none =
      makeAimCommand(nullptr, 0.5, 0.02, gimbalAt(-1.0, 0.2), TrackState::TempLost);
  EXPECT_EQ(none.t_ref_ns, 500'000'000);
  EXPECT_NEAR(none.yaw_est, -1.0, kTol);
  EXPECT_NEAR(none.pitch_est, 0.2, kTol);
  EXPECT_EQ(none.yaw_target, none.yaw_est);  // target - est = 0 exactly: hold
  EXPECT_EQ(none.pitch_target, none.pitch_est);
  EXPECT_EQ(none.yaw_rate_ff, 0.0);
  EXPECT_EQ(none.pitch_rate_ff, 0.0);
  EXPECT_FALSE(none.fire);
  EXPECT_EQ(none.state, TrackState::TempLost);

  // An invalid result (no ballistic solution) holds too, whatever else it carries.
  AimResult invalid = aimAt(0.5, 0.3, 2.0, 1.0, true);
  invalid.valid = false;
  const AimCommand cmd =
      makeAimCommand(&invalid, 0.5, 0.02, gimbalAt(-1.0, 0.2), TrackState::Tracking);
  EXPECT_EQ(cmd.yaw_target, cmd.yaw_est);
  EXPECT_EQ(cmd.pitch_target, cmd.pitch_est);
  EXPECT_EQ(cmd.yaw_rate_ff, 0.0);
  EXPECT_EQ(cmd.pitch_rate_ff, 0.0);
  EXPECT_FALSE(cmd.fire);
  EXPECT_EQ(cmd.state, TrackState::Tracking);
}

}  // namespace
}  // namespace tracker
