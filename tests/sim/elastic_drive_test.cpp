// The elastic drive against its definitions: the coupling is zero inside the play and a
// spring from the play's edge outside it; a drive set up for a resonance rings at that
// frequency with the configured damping ratio; the load feels nothing until the rotor has
// crossed half the play; and in the World under the firmware a backlashed gimbal still holds
// a setpoint.
#include "sim/plant/elastic_drive.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim/plant/gimbal_firmware.hpp"
#include "sim/plant/gimbal_mechanics.hpp"
#include "sim/world/world.hpp"

namespace {

constexpr double kDt = 1e-3;

// A free load (no friction) driven by one drive axis, integrated like MuJoCo's Euler step.
struct FreeLoad {
  double inertia, angle = 0.0, rate = 0.0;
  void step(double torque) {
    rate += kDt * torque / inertia;
    angle += kDt * rate;
  }
};

TEST(ElasticDrive, CouplingIsZeroInsideThePlayAndASpringOutside) {
  sim::ElasticDriveParams p;
  p.stiffness = 200.0;
  p.damping = 0.5;
  p.backlash = 2e-3;
  EXPECT_EQ(sim::driveCouplingTorque(p, 0.9e-3, 5.0), 0.0);
  EXPECT_EQ(sim::driveCouplingTorque(p, -1.0e-3, -5.0), 0.0);
  EXPECT_NEAR(sim::driveCouplingTorque(p, 1.5e-3, 0.2), 200.0 * 0.5e-3 + 0.5 * 0.2, 1e-12);
  EXPECT_NEAR(sim::driveCouplingTorque(p, -3e-3, 0.0), -200.0 * 2e-3, 1e-12);
}

// Rings the drive from a deflected start; returns the coupling torque per step.
std::vector<double> ring(const sim::ElasticDriveParams& p, double load_inertia, int steps) {
  sim::ElasticDriveAxis drive(p, 0.0);
  FreeLoad load{load_inertia};
  std::vector<double> torque;
  for (int k = 0; k < steps; ++k) {
    // A 2 ms push on the rotor deflects the drive, then the system is left alone.
    const double motor = k < 2 ? 1.0 : 0.0;
    const double tau = drive.step(motor, load.angle, load.rate, kDt);
    load.step(tau);
    torque.push_back(tau);
  }
  return torque;
}

TEST(ElasticDrive, RingsAtTheConfiguredResonance) {
  const double f = 50.0, rotor = 0.002, load = 0.03;
  const sim::ElasticDriveParams p = sim::driveForResonance(rotor, load, f, 0.0, 0.0);
  const std::vector<double> torque = ring(p, load, 1000);
  // Upward zero crossings of the torque over the last 0.9 s give the period.
  std::vector<double> crossings;
  for (std::size_t k = 101; k < torque.size(); ++k)
    if (torque[k - 1] < 0.0 && torque[k] >= 0.0)
      crossings.push_back((k - 1) + torque[k - 1] / (torque[k - 1] - torque[k]));
  ASSERT_GE(crossings.size(), 40u);
  const double period = (crossings.back() - crossings.front()) * kDt / (crossings.size() - 1);
  EXPECT_NEAR(1.0 / period, f, 0.02 * f);
  // Undamped: the integration adds no energy, and the little it takes (the load sees the
  // drive's mean torque per step) is below a damping ratio of 0.01.
  double early = 0.0, late = 0.0;
  for (int k = 100; k < 200; ++k) early = std::max(early, std::abs(torque[k]));
  for (int k = 900; k < 1000; ++k) late = std::max(late, std::abs(torque[k]));
  EXPECT_LE(late, early);
  const double cycles = 0.8 * f;
  EXPECT_LT(-std::log(late / early) / (2 * M_PI * cycles), 0.01);
}

TEST(ElasticDrive, DecaysWithTheConfiguredDampingRatio) {
  const double zeta = 0.05, rotor = 0.001, load = 0.009;
  const sim::ElasticDriveParams p = sim::driveForResonance(rotor, load, 40.0, zeta, 0.0);
  const std::vector<double> torque = ring(p, load, 400);
  // Successive positive peaks: their ratio is exp(-2 pi zeta / sqrt(1 - zeta^2)).
  std::vector<double> peaks;
  for (std::size_t k = 20; k + 1 < torque.size(); ++k)
    if (torque[k] > 0 && torque[k] >= torque[k - 1] && torque[k] > torque[k + 1])
      peaks.push_back(torque[k]);
  ASSERT_GE(peaks.size(), 6u);
  const double per_cycle = std::pow(peaks[5] / peaks[0], 1.0 / 5.0);
  EXPECT_NEAR(per_cycle, std::exp(-2 * M_PI * zeta / std::sqrt(1 - zeta * zeta)), 0.03);
}

TEST(ElasticDrive, TheLoadFeelsNothingUntilThePlayIsTakenUp) {
  const double backlash = 4e-3;
  const sim::ElasticDriveParams p = sim::driveForResonance(0.002, 0.03, 50.0, 0.1, backlash);
  sim::ElasticDriveAxis drive(p, 0.0);
  FreeLoad load{0.03};
  double rotor_at_contact = -1.0;
  for (int k = 0; k < 200 && rotor_at_contact < 0.0; ++k) {
    const double tau = drive.step(0.01, load.angle, load.rate, kDt);
    if (tau != 0.0) {
      rotor_at_contact = drive.rotorAngle();
      EXPECT_EQ(load.angle, 0.0);  // untouched until now
    }
    load.step(tau);
  }
  // Contact within one step's rotor travel of half the play.
  EXPECT_GE(rotor_at_contact, 0.5 * backlash);
  EXPECT_NEAR(rotor_at_contact, 0.5 * backlash, drive.rotorRate() * kDt);
}

// The World's gimbal under the firmware with an elastic, backlashed drive: it turns to a
// 0.2 rad yaw setpoint and holds it to within the play.
TEST(ElasticDrive, TheFirmwareTurnsAndHoldsABacklashedGimbal) {
  sim::Scenario s;
  s.camera.model = sim::CameraSpec::Model::Simple;
  s.mechanics.drive_resonance_hz = 40.0;
  s.mechanics.backlash_mrad = 3.0;
  sim::World world(s);
  sim::GimbalMechanics mechanics(s.mechanics, 1);
  const Eigen::Vector2d inertia = world.gimbalInertia();
  mechanics.attachDrives(inertia.x(), inertia.y(), world.gimbalYaw(), world.gimbalPitch());
  sim::GimbalFirmware firmware{sim::GimbalFirmwareParams{}};
  firmware.hold(0.2, 0.0);
  for (int k = 0; k < 2000; ++k) {
    const double t = world.time();
    const sim::GimbalTorques tau = firmware.tick(t, {world.gimbalYaw(), world.gimbalYawRate()},
                                                 {world.gimbalPitch(), world.gimbalPitchRate()});
    const sim::GimbalTorques motor{std::clamp(tau.yaw, -3.0, 3.0),
                                   std::clamp(tau.pitch, -2.0, 2.0)};
    const sim::GimbalTorques drive =
        mechanics.driveTorques(motor, world.gimbalYaw(), world.gimbalYawRate(), world.gimbalPitch(),
                               world.gimbalPitchRate(), kDt);
    world.setGimbalTorque(0.0, 0.0);
    world.setGimbalDisturbance(drive.yaw, drive.pitch);
    world.step();
  }
  EXPECT_NEAR(world.gimbalYaw(), 0.2, 2e-3);  // within the play of the setpoint
  EXPECT_NEAR(world.gimbalPitch(), 0.0, 2e-3);
}

}  // namespace
