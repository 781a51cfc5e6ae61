// The firmware model turns the tracker's relative aim command into a setpoint in its own
// angle reference: setpoint = own(t_ref) + (target - est) + rate_ff * (t - t_ref). A frame
// drift between tracker and firmware must cancel out (DESIGN.md "The aim command and the
// firmware").
#include "sim/plant/gimbal_firmware.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tracker/pipeline/tracker.hpp"

namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTick = 0.001;  // 1 kHz

Eigen::Quaterniond gimbalAt(double yaw, double pitch) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()));
}

// The gimbal turns at constant rates; the tracker sees it in its n-frame, the firmware in its
// own reference, which is the tracker's plus (yaw_drift, pitch_drift).
struct Motion {
  double yaw0, yaw_rate, pitch0, pitch_rate;
  double yawAt(double t) const { return yaw0 + yaw_rate * t; }
  double pitchAt(double t) const { return pitch0 + pitch_rate * t; }
};

struct Decision {
  double t_ref, lead;
  double yaw, pitch, yaw_rate_ff, pitch_rate_ff;
};

struct Setpoints {
  double yaw_now, pitch_now, yaw_later, pitch_later;
};

// Ticks the firmware along the motion up to t_recv, delivers the tracker's command for the
// decision, ticks once more and returns the setpoints at that tick and 50 ms later.
Setpoints firmwareSetpoints(const Motion& m, const Decision& d, double yaw_drift,
                            double pitch_drift, double t_recv) {
  GimbalFirmware firmware(GimbalFirmwareParams{});
  const auto tickAt = [&](double t) {
    firmware.tick(t, {m.yawAt(t) + yaw_drift, m.yaw_rate},
                  {m.pitchAt(t) + pitch_drift, m.pitch_rate});
  };
  int k = 0;
  for (; k * kTick <= t_recv + 1e-12; ++k) tickAt(k * kTick);
  tracker::AimResult aim;
  aim.valid = true;
  aim.yaw = d.yaw;
  aim.pitch = d.pitch;
  aim.yaw_rate_ff = d.yaw_rate_ff;
  aim.pitch_rate_ff = d.pitch_rate_ff;
  aim.fire = true;
  // The tracker knows only its own frame: the gimbal attitude at t_ref, drift-free.
  const tracker::AimCommand cmd =
      tracker::makeAimCommand(&aim, d.t_ref, d.lead, gimbalAt(m.yawAt(d.t_ref), m.pitchAt(d.t_ref)),
                              tracker::TrackState::Tracking);
  firmware.receive(cmd);
  const double t_now = k * kTick;
  tickAt(t_now);
  EXPECT_TRUE(firmware.firing());
  return {firmware.yawSetpoint(t_now), firmware.pitchSetpoint(t_now),
          firmware.yawSetpoint(t_now + 0.05), firmware.pitchSetpoint(t_now + 0.05)};
}

TEST(GimbalFirmware, RelativeCommandCancelsTheFrameDrift) {
  // The gimbal turns at 0.2 rad/s, so own(t_ref) differs from the angle on arrival by 6 mrad;
  // t_ref falls between two ticks (the firmware interpolates its history).
  const Motion motion{0.3, 0.2, 0.05, 0.1};
  const Decision d{0.2505, 0.02, 0.42, 0.15, 0.5, 0.3};
  const double t_recv = 0.280;
  const double t_now = 0.281;
  // The direction the tracker asked for, in its own frame, at time t (its decision holds for
  // t_ref + lead and moves with the feed-forward rate).
  const auto wanted_yaw = [&](double t) { return d.yaw + d.yaw_rate_ff * (t - d.t_ref - d.lead); };
  const auto wanted_pitch = [&](double t) {
    return d.pitch + d.pitch_rate_ff * (t - d.t_ref - d.lead);
  };
  for (const double yaw_drift : {0.0, 0.7, -2.0, 2.0 * kPi + 0.3}) {
    for (const double pitch_drift : {0.0, 0.02, -0.03}) {
      const Setpoints s = firmwareSetpoints(motion, d, yaw_drift, pitch_drift, t_recv);
      // In the firmware's reference, i.e. shifted by exactly the drift.
      EXPECT_NEAR(s.yaw_now, yaw_drift + wanted_yaw(t_now), 1e-9) << "yaw drift " << yaw_drift;
      EXPECT_NEAR(s.yaw_later, yaw_drift + wanted_yaw(t_now + 0.05), 1e-9)
          << "yaw drift " << yaw_drift;
      EXPECT_NEAR(s.pitch_now, pitch_drift + wanted_pitch(t_now), 1e-9)
          << "pitch drift " << pitch_drift;
      EXPECT_NEAR(s.pitch_later, pitch_drift + wanted_pitch(t_now + 0.05), 1e-9)
          << "pitch drift " << pitch_drift;
    }
  }
  // Hand-computed for one case: yaw target at t_ref 0.42 - 0.5 * 0.02 = 0.41, est 0.3501,
  // own(t_ref) 1.0501 with drift 0.7 -> setpoint 1.0501 + 0.0599 + 0.5 * 0.0305 = 1.12525.
  EXPECT_NEAR(firmwareSetpoints(motion, d, 0.7, 0.0, t_recv).yaw_now, 1.12525, 1e-9);
}

TEST(GimbalFirmware, RelativeCommandAcrossTheTrackersPlusMinusPi) {
  // The tracker's gimbal yaw passes +pi (its angles wrap there); the decision, at -3.1 rad, is
  // 0.08 rad ahead. The firmware's angles are multi-turn and do not wrap.
  const Motion motion{3.05, 0.2, 0.0, 0.0};
  const Decision d{0.2505, 0.02, -3.1, 0.0, 0.4, 0.0};
  const double t_now = 0.281;
  const double wanted = -3.1 + 2.0 * kPi + 0.4 * (t_now - d.t_ref - d.lead);  // 3.18739
  for (const double yaw_drift : {0.0, 0.7, -7.0}) {
    const Setpoints s = firmwareSetpoints(motion, d, yaw_drift, 0.0, 0.280);
    EXPECT_NEAR(s.yaw_now, yaw_drift + wanted, 1e-9) << "yaw drift " << yaw_drift;
    // The short way: within a few centiradians of where the firmware's gimbal is now.
    EXPECT_LT(std::abs(s.yaw_now - (motion.yawAt(t_now) + yaw_drift)), 0.1);
  }
}

TEST(GimbalFirmware, HoldsUntilTheFirstCommand) {
  GimbalFirmware firmware(GimbalFirmwareParams{});
  firmware.hold(1.5, 0.2);
  firmware.tick(0.0, {1.4, 0.0}, {0.1, 0.0});
  EXPECT_EQ(firmware.yawSetpoint(0.0), 1.5);
  EXPECT_EQ(firmware.pitchSetpoint(0.0), 0.2);
  EXPECT_FALSE(firmware.firing());
}

}  // namespace
}  // namespace sim
