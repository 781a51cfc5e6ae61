// World: scripted enemy and chassis motion, gimbal joints and limits, world-frame queries.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "sim/plant/gimbal_script_controller.hpp"
#include "sim/world/robot_mjcf.hpp"
#include "sim/world/world.hpp"
#include "tracker/core/angles.hpp"

namespace sim {
namespace {

Scenario spinningStrafingEnemy() {
  Scenario s;
  s.enemy.spin = {SpinProfile::Kind::Constant, 5.0};
  s.enemy.translation.kind = TranslationProfile::Kind::Strafe;
  s.enemy.translation.axis = {0.0, 1.0};
  s.enemy.translation.amplitude = 0.5;
  s.enemy.translation.period = 1.5;
  s.enemy.position = {4.0, 0.5};
  s.enemy.yaw = 0.3;
  return s;
}

void stepFor(World& w, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / w.timestep()));
  for (int i = 0; i < n; ++i) w.step();
}

TEST(World, TimestepFollowsPhysicsRate) {
  Scenario s;
  s.physics_rate = 500.0;
  World w(s);
  EXPECT_DOUBLE_EQ(w.timestep(), 0.002);
  stepFor(w, 0.1);
  EXPECT_NEAR(w.time(), 0.1, 1e-12);
}

TEST(World, EnemyArmorsFollowTheScript) {
  const Scenario s = spinningStrafingEnemy();
  World w(s);
  const std::vector<ArmorMount> mounts = armorMounts(s.enemy);
  double worst_position = 0.0, worst_heading = 0.0;
  for (int check = 0; check < 5; ++check) {
    stepFor(w, 0.37);
    const PlanarState truth = w.enemyMotion().at(w.time());
    const std::vector<ArmorPlateState> plates = w.armorPlates();
    ASSERT_EQ(plates.size(), 4u);
    for (const ArmorPlateState& p : plates) {
      const ArmorMount& m = mounts[static_cast<size_t>(p.id)];
      const double heading = truth.yaw + m.azimuth;
      const Eigen::Vector3d expected(truth.position.x() + m.radius * std::cos(heading),
                                     truth.position.y() + m.radius * std::sin(heading), m.height);
      worst_position = std::max(worst_position, (p.center - expected).norm());
      const double normal_heading = std::atan2(p.normal.y(), p.normal.x());
      worst_heading =
          std::max(worst_heading, std::abs(tracker::wrapToPi(normal_heading - heading)));
      // +15 deg: the normal tilts up (top of the plate leans back towards the centre).
      EXPECT_NEAR(std::asin(p.normal.z()), 15.0 * M_PI / 180.0, 1e-9);
    }
  }
  std::printf("armor centre error %.3g m, heading error %.3g rad\n", worst_position, worst_heading);
  EXPECT_LT(worst_position, 1e-9) << "armor centre vs ScriptedMotion (m)";
  EXPECT_LT(worst_heading, 1e-9) << "armor normal heading vs ScriptedMotion (rad)";
}

TEST(World, ArmorKeypointsMatchPlateGeometry) {
  Scenario s;
  s.enemy.type = RobotType::Hero;
  World w(s);
  for (const ArmorPlateState& p : w.armorPlates()) {
    EXPECT_EQ(p.type, tracker::ArmorType::Large);
    EXPECT_NEAR((p.keypoints[0] - p.keypoints[1]).norm(), 0.055, 1e-12);  // left bar length
    EXPECT_NEAR((p.keypoints[1] - p.keypoints[2]).norm(), 0.230, 1e-12);  // bar spacing
    // Left is the viewer's left: -y of the plate frame.
    EXPECT_LT((p.keypoints[0] - p.center).dot(p.R.col(1)), 0.0);
    EXPECT_GT((p.keypoints[0] - p.center).dot(p.R.col(2)), 0.0);  // 0 is the top
  }
}

TEST(World, OutpostPlatesPitchDownAndBalanceHasTwo) {
  Scenario s;
  s.enemy.type = RobotType::Outpost;
  World outpost(s);
  ASSERT_EQ(outpost.armorPlates().size(), 3u);
  for (const ArmorPlateState& p : outpost.armorPlates())
    EXPECT_NEAR(std::asin(p.normal.z()), -15.0 * M_PI / 180.0, 1e-9);
  s.enemy.type = RobotType::Balance;
  World balance(s);
  EXPECT_EQ(balance.armorPlates().size(), 2u);
}

// Seen from 3 m in front of any plate, its four bar ends are not hidden by the robot's own
// body (the outpost's plates at 120° once sank into a box sized for plates on its axes).
TEST(World, NoBodyHidesTheBarsOfAPlateFacingTheViewer) {
  for (const RobotType type :
       {RobotType::Infantry, RobotType::Hero, RobotType::Balance, RobotType::Outpost}) {
    Scenario s;
    s.enemy.type = type;
    const World w(s);
    const int chassis = mj_name2id(w.model(), mjOBJ_GEOM, "enemy_chassis");
    const int turret = mj_name2id(w.model(), mjOBJ_GEOM, "enemy_turret");
    ASSERT_GE(chassis, 0);
    for (const ArmorPlateState& p : w.armorPlates()) {
      const Eigen::Vector3d outward = Eigen::Vector3d(p.normal.x(), p.normal.y(), 0).normalized();
      const Eigen::Vector3d eye = p.center + 3.0 * outward;
      for (const Eigen::Vector3d& tip : p.keypoints) {
        const Eigen::Vector3d dir = tip - eye;
        int geom = -1;
        mj_ray(w.model(), w.data(), eye.data(), dir.data(), nullptr, 1, -1, &geom);
        EXPECT_NE(geom, chassis) << toString(type) << " plate " << p.armor;
        EXPECT_NE(geom, turret) << toString(type) << " plate " << p.armor;
      }
    }
  }
}

TEST(World, ChassisFollowsItsScriptWithConsistentAcceleration) {
  Scenario s;
  s.chassis.translation.kind = TranslationProfile::Kind::Strafe;
  s.chassis.translation.axis = {0.0, 1.0};
  s.chassis.translation.amplitude = 0.4;
  s.chassis.translation.period = 1.0;
  World w(s);
  const GimbalScriptController hold(s.gimbal);
  const int chassis = mj_name2id(w.model(), mjOBJ_BODY, mjcf::kChassisBody);
  const int accel = mj_name2id(w.model(), mjOBJ_SENSOR, mjcf::kImuAccelSensor);
  const int accel_adr = w.model()->sensor_adr[accel];
  double worst_position = 0.0, worst_accel = 0.0;
  for (int i = 0; i < 1500; ++i) {
    const GimbalTorques tau = hold.torque(w.time(), w.gimbalYaw(), w.gimbalYawRate(),
                                          w.gimbalPitch(), w.gimbalPitchRate());
    w.setGimbalTorque(tau.yaw, tau.pitch);
    w.step();
    const PlanarState truth = w.chassisState();
    const Eigen::Vector2d pos(w.data()->xpos[3 * chassis], w.data()->xpos[3 * chassis + 1]);
    worst_position = std::max(worst_position, (pos - truth.position).norm());
    if (i > 200) {
      // The gimbal holds yaw 0 / pitch 0, so the IMU's y axis is world y: its specific force
      // must match the script's acceleration (central difference of the script velocity).
      const double h = 1e-4;
      const double a_y = (w.chassisMotion().at(w.time() + h).velocity.y() -
                          w.chassisMotion().at(w.time() - h).velocity.y()) /
                         (2 * h);
      worst_accel = std::max(worst_accel, std::abs(w.data()->sensordata[accel_adr + 1] - a_y));
    }
  }
  std::printf("chassis position error %.3g m, IMU accel error %.4f m/s^2\n", worst_position,
              worst_accel);
  EXPECT_LT(worst_position, 1e-9) << "chassis position vs script (m)";
  // Peak acceleration is 0.4 (2 pi)^2 = 15.8 m/s^2; one-step lag is 2 pi / 1000 of it.
  EXPECT_LT(worst_accel, 0.12) << "IMU specific force y vs script acceleration (m/s^2)";
}

TEST(World, TorquesAreClampedToTheLimits) {
  World w(Scenario{});
  w.setGimbalTorque(100.0, -100.0);
  EXPECT_DOUBLE_EQ(w.yawTorque(), 3.0);
  EXPECT_DOUBLE_EQ(w.pitchTorque(), -2.0);
  EXPECT_THROW(w.setGimbalTorque(NAN, 0.0), std::invalid_argument);
}

TEST(World, PitchJointLimitsHold) {
  // Full torque into each stop: the barrel hits it at ~20 rad/s, so it can cross by up to
  // one physics step of travel (0.02 rad) before the limit constraint acts, then rests on it.
  Scenario s;
  World w(s);
  double highest = -1.0, lowest = 1.0;
  w.setGimbalTorque(0.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    w.step();
    highest = std::max(highest, w.gimbalPitch());
  }
  const double resting_high = w.gimbalPitch();
  w.setGimbalTorque(0.0, -2.0);
  for (int i = 0; i < 1000; ++i) {
    w.step();
    lowest = std::min(lowest, w.gimbalPitch());
  }
  const double resting_low = w.gimbalPitch();
  std::printf("pitch peak %.4f rest %.5f (max %.2f); peak %.4f rest %.5f (min %.2f)\n", highest,
              resting_high, s.gimbal.pitch_max, lowest, resting_low, s.gimbal.pitch_min);
  EXPECT_NEAR(resting_high, s.gimbal.pitch_max, 0.002) << "pitch resting on the upper stop (rad)";
  EXPECT_NEAR(resting_low, s.gimbal.pitch_min, 0.002) << "pitch resting on the lower stop (rad)";
  EXPECT_LE(highest, s.gimbal.pitch_max + 0.02) << "peak overshoot past the upper stop";
  EXPECT_GE(lowest, s.gimbal.pitch_min - 0.02) << "peak overshoot past the lower stop";
}

TEST(World, SweepControllerTracksTheYawSweep) {
  Scenario s;
  s.gimbal.sweep_yaw_amplitude = 0.3;
  s.gimbal.sweep_period = 2.0;
  s.gimbal.pitch = 0.1;
  World w(s);
  const GimbalScriptController sweep(s.gimbal);
  double worst_yaw = 0.0, worst_pitch = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const GimbalTorques tau = sweep.torque(w.time(), w.gimbalYaw(), w.gimbalYawRate(),
                                           w.gimbalPitch(), w.gimbalPitchRate());
    w.setGimbalTorque(tau.yaw, tau.pitch);
    w.step();
    if (w.time() > 1.0) {
      worst_yaw = std::max(worst_yaw, std::abs(w.gimbalYaw() - sweep.yawReference(w.time())));
      worst_pitch = std::max(worst_pitch, std::abs(w.gimbalPitch() - 0.1));
    }
  }
  std::printf("sweep yaw error %.4f rad, pitch hold error %.5f rad\n", worst_yaw, worst_pitch);
  EXPECT_LT(worst_yaw, 0.02) << "yaw tracking error (rad)";
  EXPECT_LT(worst_pitch, 0.01) << "pitch hold error (rad)";
}

TEST(World, CameraImuAndMuzzlePosesAtRest) {
  Scenario s;
  World w(s);
  const Pose cam = w.cameraPose();
  EXPECT_TRUE(cam.position.isApprox(Eigen::Vector3d(0.08, 0.0, 0.45), 1e-12));
  EXPECT_TRUE(cam.R.col(0).isApprox(-Eigen::Vector3d::UnitY(), 1e-12));  // x right
  EXPECT_TRUE(cam.R.col(1).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));  // y down
  EXPECT_TRUE(cam.R.col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));   // z forward
  EXPECT_TRUE(w.imuPose().position.isApprox(Eigen::Vector3d(0, 0, 0.40), 1e-12));
  EXPECT_TRUE(w.imuPose().R.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_TRUE(w.muzzlePose().position.isApprox(Eigen::Vector3d(0.12, 0, 0.40), 1e-12));

  // Positive pitch raises the barrel and the camera's forward axis.
  w.setGimbalAngles(0.5, 0.2);
  const Eigen::Vector3d forward = w.cameraPose().R.col(2);
  EXPECT_NEAR(std::asin(forward.z()), 0.2, 1e-12);
  EXPECT_NEAR(std::atan2(forward.y(), forward.x()), 0.5, 1e-12);
  const Eigen::Vector3d barrel = w.muzzlePose().R.col(0);
  EXPECT_NEAR(std::asin(barrel.z()), 0.2, 1e-12);
}

TEST(World, CameraMountErrorRotatesTheCamera) {
  Scenario s;
  s.camera.mount_error_rad = {0.0, 0.0, 0.01};  // yaw error about b-frame z
  World w(s);
  const Eigen::Vector3d forward = w.cameraPose().R.col(2);
  EXPECT_NEAR(std::atan2(forward.y(), forward.x()), 0.01, 1e-12);
}

TEST(World, BadSpecsAreClearErrors) {
  Scenario s;
  s.gimbal.pitch = 1.0;
  try {
    World w(s);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gimbal.pitch 1 lies outside"), std::string::npos)
        << e.what();
  }
  Scenario n;
  n.enemy.number = 12;
  EXPECT_THROW(World{n}, std::invalid_argument);
}

// MuJoCo only logs a warning and carries on (here with a reset state); the run must not.
TEST(World, MujocoWarningsBecomeErrors) {
  World w{Scenario{}};
  stepFor(w, 0.01);
  EXPECT_NO_THROW(w.throwOnWarnings());
  mjData* d = w.mutableData();
  for (int i = 0; i < w.model()->nv; ++i) d->qvel[i] = std::nan("");
  // MuJoCo's default handler would also append to MUJOCO_LOG.TXT in the working directory.
  void (*const saved)(const char*) = mju_user_warning;
  mju_user_warning = [](const char*) {};
  w.step();
  mju_user_warning = saved;
  try {
    w.throwOnWarnings();
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo warning: bad qvel (the simulation is unstable)"),
              std::string::npos)
        << e.what();
  }
}

TEST(World, ScenarioNameIsEscapedInTheMjcf) {
  Scenario s;
  s.name = "a\"b<&>'c";
  EXPECT_NE(sceneMjcf(s).find("model=\"aimloop_a&quot;b&lt;&amp;&gt;&apos;c\""), std::string::npos);
  EXPECT_NO_THROW(World{s});
  s.name = std::string("a\0b", 3);
  EXPECT_THROW(World{s}, std::invalid_argument);
}

}  // namespace
}  // namespace sim
