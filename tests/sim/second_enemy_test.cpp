// The second enemy robot (second_enemy): its plates in the world and in ground truth with
// their robot, its own motion stream, hits on it through the armor sensor and in the
// metrics, and its scenario keys.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "sim/plant/projectile_field.hpp"
#include "sim/run/metrics.hpp"
#include "sim/run/scenario_loader.hpp"
#include "sim/sensors/camera_model.hpp"
#include "sim/sensors/ground_truth.hpp"
#include "sim/world/robot_mjcf.hpp"
#include "sim/world/world.hpp"

namespace sim {
namespace {

using ::testing::HasSubstr;

// The first enemy at 4 m straight ahead, the second (a hero, number 1) 5 m out to the left,
// both standing still with armor 0 facing us.
Scenario twoEnemies() {
  Scenario s;
  s.enemy.position = {4.0, 0.0};
  s.enemy.yaw = M_PI;
  s.enemy.spin = {SpinProfile::Kind::Constant, 0.0};
  s.second_enemy.enabled = true;
  s.second_enemy.robot.type = RobotType::Hero;
  s.second_enemy.robot.number = 1;
  s.second_enemy.robot.position = {5.0, 1.0};
  s.second_enemy.robot.yaw = M_PI + std::atan2(1.0, 5.0);
  s.second_enemy.robot.spin = {SpinProfile::Kind::Constant, 0.0};
  return s;
}

TEST(SecondEnemy, WorldListsEightPlatesWithTheirRobotsAtTheirMounts) {
  const Scenario s = twoEnemies();
  World w(s);
  ASSERT_EQ(w.robotCount(), 2);
  const std::vector<ArmorPlateState> plates = w.armorPlates();
  ASSERT_EQ(plates.size(), 8u);
  const std::vector<ArmorMount> mounts = armorMounts(s.second_enemy.robot);
  double worst = 0.0;
  for (std::size_t i = 0; i < plates.size(); ++i) {
    const ArmorPlateState& p = plates[i];
    EXPECT_EQ(p.id, static_cast<int>(i));
    EXPECT_EQ(p.robot, i < 4 ? 0 : 1);
    EXPECT_EQ(p.armor, static_cast<int>(i % 4));
    EXPECT_EQ(p.type, i < 4 ? tracker::ArmorType::Small : tracker::ArmorType::Large);
    if (p.robot != 1) continue;
    const ArmorMount& m = mounts[static_cast<std::size_t>(p.armor)];
    const PlanarState truth = w.robotState(1);
    const double heading = truth.yaw + m.azimuth;
    const Eigen::Vector3d expected(truth.position.x() + m.radius * std::cos(heading),
                                   truth.position.y() + m.radius * std::sin(heading), m.height);
    worst = std::max(worst, (p.center - expected).norm());
  }
  EXPECT_LT(worst, 1e-9) << "second robot's plate centres vs its script (m)";
}

TEST(SecondEnemy, GroundTruthNamesEachPlatesRobotAndNumberAndSeesBoth) {
  const Scenario s = twoEnemies();
  World w(s);
  const FrameGroundTruth truth = computeGroundTruth(w, CameraModel(s.camera));
  ASSERT_EQ(truth.armors.size(), 8u);
  for (const ArmorGroundTruth& a : truth.armors) {
    EXPECT_EQ(a.robot, a.id < 4 ? 0 : 1);
    EXPECT_EQ(a.number, a.robot == 0 ? 3 : 1);
    EXPECT_EQ(a.color, s.enemy.color);  // the second wears the enemy's colour
  }
  // Armor 0 of each faces us; the second robot stands beside the first, not behind it.
  EXPECT_TRUE(truth.armors[0].visible());
  EXPECT_TRUE(truth.armors[4].visible());
  EXPECT_NEAR(truth.armors[4].distance, std::hypot(5.0, 1.0) - s.second_enemy.robot.r1, 0.2);
}

TEST(SecondEnemy, MovesOnItsOwnRandomStream) {
  Scenario s = twoEnemies();
  const SpinProfile evasive{SpinProfile::Kind::Evasive, 0.0, 0.0, 2.0, 4.0, 9.0};
  s.enemy.spin = evasive;
  s.second_enemy.robot.spin = evasive;
  s.second_enemy.robot.yaw = s.enemy.yaw;
  World w(s);
  double largest = 0.0;
  for (double t = 0.5; t < 6.0; t += 0.5)
    largest = std::max(largest,
                       std::abs(w.robotMotion(0).at(t).yaw_rate - w.robotMotion(1).at(t).yaw_rate));
  EXPECT_GT(largest, 1.0) << "the same evasive keys must draw different rates (rad/s)";
  // And the first robot's draw does not depend on the second's presence.
  Scenario one = s;
  one.second_enemy.enabled = false;
  World w1(one);
  EXPECT_EQ(w1.robotCount(), 1);
  EXPECT_EQ(w1.armorPlates().size(), 4u);
  for (double t = 0.5; t < 6.0; t += 0.5)
    EXPECT_EQ(w1.robotMotion(0).at(t).yaw, w.robotMotion(0).at(t).yaw);
}

// One projectile straight into the second robot's armor 0 registers on it, through the same
// sensor rules (a second, too soon on the same module, is rejected).
TEST(SecondEnemy, HitsOnItRegisterThroughTheArmorSensorAndCountApart) {
  const Scenario s = twoEnemies();
  World world(s);
  ArmorSensorSpec sensor;
  sensor.min_hit_interval_ms = 50.0;
  ProjectileField field(world, s.shooter.drag_k, sensor);
  const auto shootAt = [&](int id) {
    const ArmorPlateState plate = world.armorPlates().at(static_cast<std::size_t>(id));
    field.launch(world.time(), plate.center + 0.05 * plate.normal, -20.0 * plate.normal);
    for (int i = 0; i < 50 && field.inFlight() > 0; ++i) {
      field.step(world.time(), world.timestep(), world.armorPlates());
      world.step();
    }
    return field.outcomes().back();
  };
  const ShotOutcome first = shootAt(4);
  EXPECT_TRUE(first.hit);
  EXPECT_EQ(first.plate, 4);
  EXPECT_EQ(first.robot, 1);
  const ShotOutcome again = shootAt(4);  // within 50 ms of the last hit on that module
  EXPECT_FALSE(again.hit);
  ASSERT_TRUE(again.rejected);
  EXPECT_EQ(*again.rejected, ImpactVerdict::TooSoon);
  const ShotOutcome on_first = shootAt(0);
  EXPECT_TRUE(on_first.hit);
  EXPECT_EQ(on_first.robot, 0);

  RunMetrics metrics(tracker::BallisticsParams{}, s.enemy.color);
  metrics.setSecondEnemy(4);
  const nlohmann::json m = metrics.toJson(1.0, field.outcomes());
  EXPECT_EQ(m["hits"], 2);
  EXPECT_EQ(m["hits_second_enemy"], 1);
  EXPECT_EQ(m["hits_rejected"], 1);
  EXPECT_TRUE(m["time_to_kill_s"].is_null());
  EXPECT_TRUE(m["target_switches"] == 0);
  EXPECT_TRUE(m["track_share_second_enemy"].is_null());  // no aim samples
}

// Each robot has its own HP: 30 hits on the second kill it, not the first.
TEST(SecondEnemy, EachRobotHasItsOwnTimeToKill) {
  std::vector<ShotOutcome> outcomes;
  for (int i = 0; i < 45; ++i) {
    ShotOutcome o;
    o.hit = true;
    o.t_end = 0.1 * (i + 1);
    o.robot = i % 3 == 0 ? 0 : 1;  // 15 on the first, 30 on the second
    o.plate = o.robot * 4;
    outcomes.push_back(o);
  }
  RunMetrics two(tracker::BallisticsParams{}, tracker::Color::Red);
  two.setSecondEnemy(4);
  const nlohmann::json m = two.toJson(5.0, outcomes);
  EXPECT_EQ(m["hits"], 45);
  EXPECT_EQ(m["hits_second_enemy"], 30);
  EXPECT_TRUE(m["time_to_kill_s"].is_null());
  EXPECT_NEAR(m["time_to_kill_second_s"].get<double>(), 4.5, 1e-12);  // the 45th shot
  // Without a second enemy the new metrics are null and the old ones unchanged.
  RunMetrics one(tracker::BallisticsParams{}, tracker::Color::Red);
  for (ShotOutcome& o : outcomes) o.robot = 0;
  const nlohmann::json m1 = one.toJson(5.0, outcomes);
  EXPECT_NEAR(m1["time_to_kill_s"].get<double>(), 3.0, 1e-12);
  EXPECT_TRUE(m1["hits_second_enemy"].is_null());
  EXPECT_TRUE(m1["target_switches"].is_null());
}

// Aim samples: the nearest plate over both robots' plates decides the aimed robot; a change
// between samples is a switch; the aim error is measured against the plate aimed at.
TEST(SecondEnemy, AimSamplesCountSwitchesAndShare) {
  RunMetrics metrics(tracker::BallisticsParams{}, tracker::Color::Red);
  metrics.setSecondEnemy(1);
  const std::vector<Eigen::Vector3d> plates{{3.0, -0.5, 0.15}, {3.0, 0.5, 0.15}};
  const auto platesAt = [&](double) { return plates; };
  OwnTruth own;
  own.pivot_world = {0.0, 0.0, 0.4};
  // Aim at the second, the first, the second, the second: 2 switches, 3 of 4 on the second.
  const double ys[4] = {0.45, -0.45, 0.5, 0.55};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d aim(3.0, ys[k], 0.15);
    metrics.addAimSample(0.01 * k, aim, (aim - own.pivot_world).normalized(), own, platesAt);
  }
  const nlohmann::json m = metrics.toJson(1.0, {});
  EXPECT_EQ(m["target_switches"], 2);
  EXPECT_DOUBLE_EQ(m["track_share_second_enemy"].get<double>(), 0.75);
  // The barrel points straight at each aimed plate: the error is the ballistic drop only
  // (about 30 mrad at 3 m), the same for both plates, far below the 330 mrad between them.
  EXPECT_LT(m["aim_error_p95_mrad"].get<double>(), 60.0);
  EXPECT_NEAR(m["aim_error_p95_mrad"].get<double>(), m["aim_error_rms_mrad"].get<double>(), 2.0);
}

class SecondEnemyKeys : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("second_enemy_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& text) {
    const std::string path = (dir_ / "x.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(SecondEnemyKeys, DefaultsAndEnemyKeysLoad) {
  const Scenario off = loadScenario(write("{}\n"));
  EXPECT_FALSE(off.second_enemy.enabled);
  const Scenario on = loadScenario(write("second_enemy: {enabled: true}\n"));
  EXPECT_TRUE(on.second_enemy.enabled);
  EXPECT_EQ(on.second_enemy.robot.type, RobotType::Infantry);
  EXPECT_EQ(on.second_enemy.robot.number, 4);
  EXPECT_EQ(on.second_enemy.robot.position, Eigen::Vector2d(5.5, 1.2));
  EXPECT_EQ(on.second_enemy.robot.spin.rate, 6.0);
  const Scenario set = loadScenario(
      write("second_enemy: {enabled: true, type: hero, translation: {kind: strafe, axis: [0, "
            "2], amplitude: 0.3}}\n"),
      {"second_enemy.spin.rate=-3", "second_enemy.position=[6,-1]"});
  EXPECT_EQ(set.second_enemy.robot.type, RobotType::Hero);
  EXPECT_EQ(set.second_enemy.robot.spin.rate, -3.0);
  EXPECT_EQ(set.second_enemy.robot.position, Eigen::Vector2d(6, -1));
  EXPECT_EQ(set.second_enemy.robot.translation.axis, Eigen::Vector2d(0, 1));  // normalised
  // The budget factor's override turns it off.
  EXPECT_FALSE(
      loadScenario(write("second_enemy: {enabled: true}\n"), {"second_enemy.enabled=false"})
          .second_enemy.enabled);
}

TEST_F(SecondEnemyKeys, BadKeysNameTheFileAndKey) {
  const auto error = [&](const std::string& text) {
    try {
      loadScenario(write(text));
    } catch (const tracker::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(error("second_enemy: {color: blue}\n"),
              HasSubstr("x.yaml: second_enemy: unknown key \"color\""));
  EXPECT_THAT(error("second_enemy: {number: 9}\n"), HasSubstr("x.yaml: second_enemy.number"));
  EXPECT_THAT(error("second_enemy: {spin: {kind: evasive, min_rate: 5, max_rate: 4}}\n"),
              HasSubstr("x.yaml: second_enemy.spin.min_rate"));
  EXPECT_THAT(error("second_enemy: ~\n"), HasSubstr("x.yaml: second_enemy"));
}

}  // namespace
}  // namespace sim
