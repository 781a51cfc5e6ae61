// The oracle's target model: the script's plates at any time, and, limited to the present
// (predictFrom), the present state extrapolated at constant velocity and spin rate.
#include <cmath>

#include <gtest/gtest.h>

#include "sim/links/oracle_target.hpp"
#include "sim/world/world.hpp"

namespace sim {
namespace {

Scenario enemyWith(TranslationProfile translation, double spin_rate) {
  Scenario s;
  s.enemy.position = {4.0, 0.0};
  s.enemy.spin = {SpinProfile::Kind::Constant, spin_rate};
  s.enemy.translation = translation;
  return s;
}

void stepTo(World& w, double t) {
  while (w.time() < t - 0.5 * w.timestep()) w.step();
}

TEST(OracleTarget, KnowsThePlatesAtAnyTime) {
  TranslationProfile path;
  path.kind = TranslationProfile::Kind::Waypoints;
  path.waypoints = {{4.0, 1.0}, {3.0, 1.0}};
  path.speed = 2.0;
  World w(enemyWith(path, 5.0));
  const OracleTarget oracle(w);
  stepTo(w, 1.3);  // past the stop at the corner at 1.0 s
  const std::vector<tracker::PredictedArmor> predicted = oracle.armorsAt(w.time());
  ASSERT_EQ(predicted.size(), w.armorPlates().size());
  for (std::size_t i = 0; i < predicted.size(); ++i) {
    const ArmorPlateState& plate = w.armorPlates()[i];
    EXPECT_LT((predicted[i].position - plate.center).norm(), 1e-9);
    EXPECT_NEAR(predicted[i].yaw, std::atan2(plate.normal.y(), plate.normal.x()), 1e-9);
  }
}

TEST(OracleTarget, FromThePresentExtrapolatesAtConstantVelocityAndSpin) {
  TranslationProfile straight;
  straight.kind = TranslationProfile::Kind::ConstantVelocity;
  straight.velocity = {0.5, -1.0};
  World w(enemyWith(straight, 6.0));
  OracleTarget exact(w);
  OracleTarget causal(w);
  causal.predictFrom(0.2);
  // Motion at constant velocity and spin: the present tells the future exactly.
  const auto a = exact.armorsAt(0.6), b = causal.armorsAt(0.6);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT((a[i].position - b[i].position).norm(), 1e-9);
    EXPECT_NEAR(a[i].yaw, b[i].yaw, 1e-9);
  }
}

TEST(OracleTarget, FromThePresentDoesNotSeeTheCorner) {
  TranslationProfile path;
  path.kind = TranslationProfile::Kind::Waypoints;
  // 1 m north at up to 2 m/s and 4 m/s^2: speeding up for 0.5 s, braking to the corner at
  // 1.0 s; then west.
  path.waypoints = {{4.0, 1.0}, {3.0, 1.0}};
  path.speed = 2.0;
  path.max_accel = 4.0;
  World w(enemyWith(path, 0.0));
  OracleTarget exact(w);
  OracleTarget causal(w);
  causal.predictFrom(0.9);  // 0.02 m short of the corner, braking through 0.4 m/s
  // At 1.3 s the robot is 0.18 m west of the corner; from 0.9 s it seems 0.14 m north of it.
  const Eigen::Vector3d truth = exact.centerAt(1.3), guess = causal.centerAt(1.3);
  EXPECT_NEAR(truth.x(), 3.82, 1e-6);
  EXPECT_NEAR(truth.y(), 1.0, 1e-6);
  EXPECT_NEAR(guess.x(), 4.0, 1e-6);
  EXPECT_NEAR(guess.y(), 1.14, 1e-6);
}

}  // namespace
}  // namespace sim
