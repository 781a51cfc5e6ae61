// Terrain (arena.ramps, arena.bumps) and the enemy's chassis resting on it: heights against
// the analytic profiles, the drawn geometry against them, the chassis' pitch on a slope and
// its plates raised, the plate-height oscillation of a robot spinning on a bump, velocities
// against finite differences of the pose, and the flat floor unchanged.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "sim/world/chassis_rest.hpp"
#include "sim/world/robot_mjcf.hpp"
#include "sim/world/terrain.hpp"
#include "sim/world/world.hpp"

namespace sim {
namespace {

// A point given in a feature's frame (u along its yaw, v to the left), in world x, y.
Eigen::Vector2d at(const Eigen::Vector2d& centre, double yaw, double u, double v) {
  return centre + u * Eigen::Vector2d(std::cos(yaw), std::sin(yaw)) +
         v * Eigen::Vector2d(-std::sin(yaw), std::cos(yaw));
}

RampSpec testRamp() {
  RampSpec r;
  r.position = {3.0, 1.0};
  r.yaw = 0.6;
  r.length = 1.0;
  r.width = 0.8;
  r.height = 0.2;
  r.plateau = 0.5;
  return r;
}

BumpSpec testBump() {
  BumpSpec b;
  b.position = {2.0, -1.0};
  b.yaw = 0.3;
  b.length = 2.0;
  b.width = 0.3;
  b.height = 0.04;
  return b;
}

TEST(Terrain, RampRisesLinearlyToItsPlateauThenDrops) {
  const RampSpec r = testRamp();
  const Terrain terrain({r}, {});
  struct Case {
    double u, v, height;
  };
  // Slope 0.2 over 1 m from u = -0.5, plateau to u = 1.0, 0.4 m either side.
  const Case cases[] = {{-0.6, 0.0, 0.0},  {-0.5, 0.0, 0.0}, {-0.25, 0.1, 0.05}, {0.0, -0.3, 0.1},
                        {0.3, 0.39, 0.16}, {0.7, 0.0, 0.2},  {0.99, -0.2, 0.2},  {1.01, 0.0, 0.0},
                        {0.0, 0.41, 0.0},  {0.2, -0.45, 0.0}};
  for (const Case& c : cases)
    EXPECT_NEAR(terrain.height(at(r.position, r.yaw, c.u, c.v)), c.height, 1e-12)
        << "u " << c.u << " v " << c.v;
  const Eigen::Vector2d slope = terrain.gradient(at(r.position, r.yaw, 0.1, 0.0));
  EXPECT_NEAR((slope - 0.2 * Eigen::Vector2d(std::cos(0.6), std::sin(0.6))).norm(), 0.0, 1e-12);
  EXPECT_NEAR(terrain.gradient(at(r.position, r.yaw, 0.7, 0.0)).norm(), 0.0, 1e-15);
}

TEST(Terrain, BumpIsARaisedCosineAcrossItsWidth) {
  const BumpSpec b = testBump();
  const Terrain terrain({}, {b});
  // h = 0.04 cos^2(pi v / 0.3): peak on the centre line, half at v = w/4, floor at w/2.
  EXPECT_NEAR(terrain.height(at(b.position, b.yaw, 0.5, 0.0)), 0.04, 1e-12);
  EXPECT_NEAR(terrain.height(at(b.position, b.yaw, -0.9, 0.075)), 0.02, 1e-12);
  EXPECT_NEAR(terrain.height(at(b.position, b.yaw, 0.0, -0.05)), 0.03, 1e-12);  // cos^2(pi/6)
  EXPECT_NEAR(terrain.height(at(b.position, b.yaw, 0.0, 0.15)), 0.0, 1e-12);
  EXPECT_EQ(terrain.height(at(b.position, b.yaw, 1.01, 0.0)), 0.0);  // past its end
  // Steepest at v = w/4: dh/dv = -h pi / w, across the bump.
  const Eigen::Vector2d g = terrain.gradient(at(b.position, b.yaw, 0.0, 0.075));
  const Eigen::Vector2d left(-std::sin(b.yaw), std::cos(b.yaw));
  EXPECT_NEAR((g - (-0.04 * M_PI / 0.3) * left).norm(), 0.0, 1e-12);
}

TEST(Terrain, WhereFeaturesOverlapTheHighestSurfaceCounts) {
  RampSpec r;
  r.position = {0.0, 0.0};
  r.height = 0.2;  // slope 0.2 over 1 m
  BumpSpec b;
  b.position = {-0.4, 0.0};
  b.yaw = M_PI / 2;  // long axis along y: the profile runs along x, the ramp's uphill axis
  b.height = 0.05;   // 0.3 m wide: from x = -0.55 to -0.25
  const Terrain terrain({r}, {b});
  EXPECT_NEAR(terrain.height({-0.4, 0.0}), 0.05, 1e-12);  // the bump's crest above the ramp's 0.02
  EXPECT_NEAR(terrain.height({-0.45, 0.0}), 0.0375, 1e-12);  // its flank (ramp: 0.01)
  EXPECT_NEAR(terrain.height({-0.27, 0.0}), 0.046, 1e-12);   // the ramp (bump: 0.002)
  EXPECT_NEAR(terrain.height({0.0, 0.0}), 0.1, 1e-12);       // the ramp alone
  EXPECT_EQ(Terrain().height({0.3, 0.2}), 0.0);
}

double pitchOf(const Eigen::Matrix3d& R) {  // nose-up angle of the body's x axis
  return std::atan2(R(2, 0), std::hypot(R(0, 0), R(1, 0)));
}
double rollOf(const Eigen::Matrix3d& R) {  // left-side-up angle of the body's y axis
  return std::atan2(R(2, 1), std::hypot(R(0, 1), R(1, 1)));
}

PlanarState standing(const Eigen::Vector2d& position, double yaw) {
  PlanarState s;
  s.position = position;
  s.yaw = yaw;
  return s;
}

TEST(ChassisRest, OnASlopeTheChassisPitchesByItsAngle) {
  RampSpec r;
  r.position = {3.0, 0.0};
  r.yaw = 0.4;
  r.length = 1.5;
  r.width = 1.5;
  r.height = 0.3;  // slope 0.2
  const Terrain terrain({r}, {});
  const Eigen::Vector2d wheelbase(0.4, 0.4);
  const double angle = std::atan(0.2);
  // Facing uphill: pitch atan(s), no roll, the origin on the slope (0.15 m at the centre).
  const ChassisPose up = restOn(terrain, standing(r.position, r.yaw), wheelbase);
  EXPECT_NEAR(pitchOf(up.rotation()), angle, 1e-6);
  EXPECT_NEAR(rollOf(up.rotation()), 0.0, 1e-6);
  EXPECT_NEAR(up.position.z(), 0.15, 1e-12);
  EXPECT_FALSE(up.level);
  // Facing across (slope rising to its right): rolls by the same angle, right side up.
  const ChassisPose across = restOn(terrain, standing(r.position, r.yaw + M_PI / 2), wheelbase);
  EXPECT_NEAR(pitchOf(across.rotation()), 0.0, 1e-6);
  EXPECT_NEAR(rollOf(across.rotation()), -angle, 1e-6);
  // Any heading: the body's z axis is the slope's normal, its yaw the script's.
  const Eigen::Vector2d uphill(std::cos(r.yaw), std::sin(r.yaw));
  const Eigen::Vector3d normal =
      Eigen::Vector3d(-0.2 * uphill.x(), -0.2 * uphill.y(), 1.0).normalized();
  for (const double yaw : {-2.0, 0.3, 1.1, 2.9}) {
    const ChassisPose p =
        restOn(terrain, standing(at(r.position, r.yaw, 0.1, -0.2), yaw), wheelbase);
    EXPECT_NEAR((p.rotation().col(2) - normal).norm(), 0.0, 1e-12) << "yaw " << yaw;
    const Eigen::Vector3d x = p.rotation().col(0);
    EXPECT_NEAR(std::remainder(std::atan2(x.y(), x.x()) - yaw, 2 * M_PI), 0.0, 0.03);
  }
}

TEST(ChassisRest, ABalanceRobotRollsOnItsTwoWheelsButHoldsItsPitchLevel) {
  RampSpec r;
  r.position = {0.0, 0.0};
  r.length = 2.0;
  r.width = 2.0;
  r.height = 0.4;  // slope 0.2 along x
  const Terrain terrain({r}, {});
  const ChassisPose uphill =
      restOn(terrain, standing({0.0, 0.0}, 0.0), defaultWheelbase(RobotType::Balance));
  EXPECT_TRUE(uphill.level);
  EXPECT_NEAR(uphill.position.z(), 0.2, 1e-12);
  const ChassisPose across =
      restOn(terrain, standing({0.0, 0.0}, M_PI / 2), defaultWheelbase(RobotType::Balance));
  EXPECT_NEAR(rollOf(across.rotation()), -std::atan(0.2), 1e-6);
}

TEST(ChassisRest, FlatFloorGivesThePlanarScriptExactly) {
  PlanarState s = standing({4.0, -0.5}, 0.7);
  s.velocity = {0.3, -0.2};
  s.yaw_rate = 5.0;
  const ChassisPose p = restOn(Terrain(), s, {0.4, 0.4});
  EXPECT_TRUE(p.level);
  EXPECT_EQ(p.position, Eigen::Vector3d(4.0, -0.5, 0.0));
  EXPECT_EQ(p.velocity, Eigen::Vector3d(0.3, -0.2, 0.0));
  EXPECT_EQ(p.angular_velocity, Eigen::Vector3d(0.0, 0.0, 5.0));
  EXPECT_EQ(p.orientation().w(), std::cos(0.35));
  EXPECT_EQ(p.orientation().z(), std::sin(0.35));
  EXPECT_EQ(p.orientation().x(), 0.0);
}

// Velocities against central differences of the pose (h = 1e-5 s: differencing error ~1e-8).
struct Differences {
  double velocity = 0.0, angular = 0.0, tilt_rate = 0.0;
};
Differences worstDifference(const Terrain& terrain, const ScriptedMotion& motion, double t0) {
  const double h = 1e-5;
  const Eigen::Vector2d wheelbase(0.4, 0.4);
  Differences worst;
  for (double t = t0; t < t0 + 1.0; t += 0.0137) {
    const ChassisPose p = restOn(terrain, motion.at(t), wheelbase);
    const ChassisPose before = restOn(terrain, motion.at(t - h), wheelbase);
    const ChassisPose after = restOn(terrain, motion.at(t + h), wheelbase);
    const Eigen::Vector3d v = (after.position - before.position) / (2 * h);
    const Eigen::AngleAxisd turn(after.orientation() * before.orientation().inverse());
    const Eigen::Vector3d w = turn.axis() * turn.angle() / (2 * h);
    worst.velocity = std::max(worst.velocity, (v - p.velocity).norm());
    worst.angular = std::max(worst.angular, (w - p.angular_velocity).norm());
    worst.tilt_rate =
        std::max(worst.tilt_rate, (w - Eigen::Vector3d(0, 0, p.angular_velocity.z())).norm());
  }
  return worst;
}

TEST(ChassisRest, VelocitiesFollowTheTerrainSlope) {
  BumpSpec b;
  b.position = {1.0, 0.0};
  b.yaw = M_PI / 2;  // across the robot's path along x
  b.length = 3.0;
  b.width = 0.3;
  b.height = 0.04;
  const Terrain terrain({}, {b});
  // Driving straight over it, no spin: pure pitch, exact rates.
  TranslationProfile drive;
  drive.kind = TranslationProfile::Kind::ConstantVelocity;
  drive.velocity = {0.6, 0.0};
  const ScriptedMotion straight(SpinProfile{}, drive, {0.5, 0.0}, 0.0, 1);
  const Differences d1 = worstDifference(terrain, straight, 0.05);
  std::printf("straight: velocity %.3g m/s, angular %.3g rad/s (tilt rate up to %.3g)\n",
              d1.velocity, d1.angular, d1.tilt_rate);
  EXPECT_LT(d1.velocity, 1e-6);
  EXPECT_LT(d1.angular, 1e-6);
  EXPECT_GT(d1.tilt_rate, 0.1);  // it does pitch
  // Spinning across it: pitch and roll together.
  drive.velocity = {0.4, 0.1};
  const ScriptedMotion spinning(SpinProfile{SpinProfile::Kind::Constant, 6.0}, drive, {0.6, -0.1},
                                0.2, 1);
  const Differences d2 = worstDifference(terrain, spinning, 0.05);
  std::printf("spinning: velocity %.3g m/s, angular %.3g rad/s (tilt rate up to %.3g)\n",
              d2.velocity, d2.angular, d2.tilt_rate);
  EXPECT_LT(d2.velocity, 1e-6);
  EXPECT_LT(d2.angular, 1e-6);
  EXPECT_GT(d2.tilt_rate, 0.5);
}

Scenario standingEnemy(const Eigen::Vector2d& position, double yaw) {
  Scenario s;
  s.enemy.spin = {SpinProfile::Kind::Constant, 0.0};
  s.enemy.position = position;
  s.enemy.yaw = yaw;
  return s;
}

TEST(TerrainWorld, PlatesOfARobotOnARampAreRaisedAndTiltedWithIt) {
  Scenario flat = standingEnemy({3.5, 0.4}, 0.0);
  Scenario sloped = flat;
  RampSpec r;
  r.position = {3.5, 0.4};
  r.length = 2.0;
  r.width = 2.0;
  r.height = 0.5;  // slope 0.25; the robot at its centre, 0.25 m up
  sloped.arena.ramps = {r};
  const World w_flat(flat), w_ramp(sloped);
  const double angle = std::atan(0.25), c = std::cos(angle), s = std::sin(angle);
  const std::vector<ArmorPlateState> before = w_flat.armorPlates(), after = w_ramp.armorPlates();
  ASSERT_EQ(before.size(), after.size());
  for (size_t i = 0; i < before.size(); ++i) {
    // Body frame = world axes at yaw 0: pitching nose-up by the slope angle about y, then
    // lifting by the slope's height under the centre.
    const Eigen::Vector3d local = before[i].center - Eigen::Vector3d(3.5, 0.4, 0.0);
    const Eigen::Vector3d expected =
        Eigen::Vector3d(3.5, 0.4, 0.25) +
        Eigen::Vector3d(c * local.x() - s * local.z(), local.y(), s * local.x() + c * local.z());
    EXPECT_NEAR((after[i].center - expected).norm(), 0.0, 1e-9) << "plate " << i;
    const double raised = after[i].center.z() - before[i].center.z();
    EXPECT_NEAR(raised, 0.25 + s * local.x() + (c - 1) * local.z(), 1e-9) << "plate " << i;
  }
  // The front plate (azimuth 0, 0.25 m out) rises 0.25 + 0.0606 - 0.0044 m.
  EXPECT_NEAR(after[0].center.z() - before[0].center.z(), 0.3062, 2e-3);
  EXPECT_NEAR(pitchOf(w_ramp.enemyPose().rotation()), angle, 1e-6);
}

TEST(TerrainWorld, SpinningOnABumpLiftsThePlatesByHalfItsPeak) {
  // A 4 cm bump 0.2 m wide under the centre of a 0.4 x 0.4 m wheelbase: at yaw 0 every wheel
  // (0.2 m out each way) is off it; at 45 deg two wheels ride its crest and two the floor,
  // and the plane through them is level at half the peak. In between at most one pair is on
  // it, so plate heights swing between the flat height and 2 cm above it, four times a turn.
  Scenario s = standingEnemy({4.0, 0.0}, 0.0);
  s.enemy.spin = {SpinProfile::Kind::Constant, 2.0};
  BumpSpec b;
  b.position = {4.0, 0.0};
  b.yaw = M_PI / 2;
  b.length = 3.0;
  b.width = 0.2;
  b.height = 0.04;
  s.arena.bumps = {b};
  World w(s);
  const double z0 = World(standingEnemy({4.0, 0.0}, 0.0)).armorPlates()[0].center.z();
  double lo = 1e9, hi = -1e9, worst_tilt = 0.0;
  while (w.time() < M_PI / 4 + 0.01) {  // a quarter turn: from yaw 0 through 45 to 90 deg
    w.step();
    const double z = w.armorPlates()[0].center.z();
    lo = std::min(lo, z);
    hi = std::max(hi, z);
    worst_tilt = std::max(worst_tilt, std::acos(std::min(1.0, w.enemyPose().rotation()(2, 2))));
  }
  std::printf("plate 0 height %.6f..%.6f m (flat %.6f), tilt up to %.2g rad\n", lo, hi, z0,
              worst_tilt);
  EXPECT_NEAR(lo, z0, 1e-5);
  EXPECT_NEAR(hi - lo, 0.02, 1e-5);
  EXPECT_LT(worst_tilt, 1e-6);
}

TEST(TerrainWorld, OffCentreOnABumpTheSpinWobblesThePlates) {
  Scenario s = standingEnemy({4.1, 0.0}, 0.0);
  s.enemy.spin = {SpinProfile::Kind::Constant, 5.0};
  BumpSpec b;
  b.position = {4.0, 0.0};
  b.yaw = M_PI / 2;
  b.length = 3.0;
  b.width = 0.3;
  b.height = 0.04;
  s.arena.bumps = {b};
  World w(s);
  double worst_tilt = 0.0;
  while (w.time() < 2 * M_PI / 5) {
    w.step();
    worst_tilt = std::max(worst_tilt, std::acos(std::min(1.0, w.enemyPose().rotation()(2, 2))));
  }
  w.throwOnWarnings();
  // Wheels on and off the bump's flank: a few degrees, never more than the wheel heights
  // allow (0..4 cm over the 0.4 m spread each way: |b|, |c| <= 0.1).
  std::printf("tilt up to %.4f rad\n", worst_tilt);
  EXPECT_GT(worst_tilt, 0.02);
  EXPECT_LE(worst_tilt, std::atan(0.1 * std::sqrt(2.0)));
}

TEST(TerrainWorld, DrawnGeometryMatchesTheHeightProfile) {
  Scenario s;
  const RampSpec r = testRamp();
  const BumpSpec b = testBump();
  s.arena.ramps = {r};
  s.arena.bumps = {b};
  const World w(s);
  const Terrain terrain({r}, {b});
  // Rays straight down over the arena group (what the camera's ground truth and the
  // projectiles see) land on the terrain's surface (to 1e-6 m: MuJoCo keeps mesh vertices
  // in single precision).
  mjtByte groups[mjNGROUP] = {0};
  groups[mjcf::kArenaGroup] = 1;
  auto surface = [&](const Eigen::Vector2d& p) {
    const mjtNum from[3] = {p.x(), p.y(), 2.0}, down[3] = {0.0, 0.0, -1.0};
    int geom = -1;
    return 2.0 - mj_ray(w.model(), w.data(), from, down, groups, 1, -1, &geom);
  };
  for (const double u : {-0.4, -0.1, 0.2, 0.45, 0.6, 0.95})
    for (const double v : {-0.35, 0.0, 0.3}) {
      const Eigen::Vector2d p = at(r.position, r.yaw, u, v);
      EXPECT_NEAR(surface(p), terrain.height(p), 1e-6) << "ramp u " << u << " v " << v;
    }
  EXPECT_NEAR(surface(at(r.position, r.yaw, 1.1, 0.0)), 0.0, 1e-9);  // past the plateau
  // The bump is drawn as its profile sampled every 1/24 of its width, joined by straight
  // lines: within 0.2 mm of the raised cosine at 4 cm over 0.3 m (exact at the samples).
  for (const double v : {0.0, -0.0125, 0.075, -0.1, 0.13, 0.1499}) {
    const Eigen::Vector2d p = at(b.position, b.yaw, 0.7, v);
    EXPECT_NEAR(surface(p), terrain.height(p), 2e-4) << "bump v " << v;
  }
  EXPECT_NEAR(surface(at(b.position, b.yaw, 0.3, 0.0)), b.height, 1e-6);
  EXPECT_NEAR(surface(at(b.position, b.yaw, 0.3, 0.16)), 0.0, 1e-9);
  EXPECT_NEAR(surface(at(b.position, b.yaw, 1.05, 0.0)), 0.0, 1e-9);
}

}  // namespace
}  // namespace sim
