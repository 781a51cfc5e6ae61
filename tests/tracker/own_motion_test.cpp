// Our own motion (issue 12 item 3): the chassis velocity integrated into a displacement,
// the moving-origin view the aim stage uses, and the compensation end to end on a strafing
// chassis -- an ArmorCvFilter fed ground-frame measurements and aimed through the view
// against the exact shot, next to the same filter fed relative measurements as before.
#include "tracker/estimation/own_motion.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "tracker/control/aim_controller.hpp"
#include "tracker/estimation/armor_cv_filter.hpp"
#include "tracker/estimation/moving_origin_target.hpp"

namespace tracker {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(OwnMotion, NothingBeforeTheFirstSample) {
  OwnMotion own;
  EXPECT_TRUE(own.displacementAt(1.0).isZero());
  EXPECT_TRUE(own.velocityAt(1.0).isZero());
  ASSERT_TRUE(own.add(1.0, Eigen::Vector3d(1, 2, 0)));
  EXPECT_TRUE(own.displacementAt(0.5).isZero());
  EXPECT_TRUE(own.velocityAt(0.5).isZero());
}

TEST(OwnMotion, ConstantAccelerationIsIntegratedExactly) {
  // v = a t along x and -a/2 t along y, sampled at 200 Hz: a velocity linear between samples,
  // whose integral the trapezoid gives exactly, also between samples.
  const Eigen::Vector3d a(2.0, -1.0, 0.0);
  OwnMotion own;
  for (int k = 0; k <= 100; ++k) own.add(k * 0.005, a * (k * 0.005));
  for (double t : {0.0, 0.1, 0.2525, 0.4999}) {
    EXPECT_LT((own.displacementAt(t) - 0.5 * a * t * t).norm(), 1e-12) << t;
    EXPECT_LT((own.velocityAt(t) - a * t).norm(), 1e-12) << t;
  }
}

TEST(OwnMotion, StrafeDisplacementWithinATenthOfAMillimetre) {
  // The regression scenario's strafe: 0.5 m amplitude, 2 s period, at 200 Hz for 3 s.
  const double A = 0.5, w = kPi;
  OwnMotion own(OwnMotionParams{10.0, 0.1});
  for (int k = 0; k <= 600; ++k) {
    const double t = k * 0.005;
    own.add(t, Eigen::Vector3d(0, A * w * std::cos(w * t), 0));
  }
  double worst = 0;
  for (int k = 0; k <= 2990; ++k) {
    const double t = k * 0.001;
    worst = std::max(worst, std::abs(own.displacementAt(t).y() - A * std::sin(w * t)));
  }
  EXPECT_LT(worst, 1e-4);
}

TEST(OwnMotion, HoldsTheLastVelocityBrieflyThenStops) {
  OwnMotion own(OwnMotionParams{1.0, 0.1});
  own.add(0.0, Eigen::Vector3d(1, 0, 0));
  own.add(1.0, Eigen::Vector3d(1, 0, 0));
  EXPECT_NEAR(own.displacementAt(1.05).x(), 1.05, 1e-12);
  EXPECT_NEAR(own.velocityAt(1.05).x(), 1.0, 1e-12);
  // The stream stopped: we are taken to have stopped 0.1 s after its last sample.
  EXPECT_NEAR(own.displacementAt(3.0).x(), 1.1, 1e-12);
  EXPECT_TRUE(own.velocityAt(3.0).isZero());
}

TEST(OwnMotion, RejectsOldAndNonFiniteSamplesAndForgetsOldOnes) {
  OwnMotion own(OwnMotionParams{0.5, 0.1});
  EXPECT_TRUE(own.add(0.0, Eigen::Vector3d(1, 0, 0)));
  EXPECT_FALSE(own.add(0.0, Eigen::Vector3d(5, 0, 0)));
  EXPECT_FALSE(own.add(-1.0, Eigen::Vector3d(5, 0, 0)));
  EXPECT_FALSE(own.add(0.1, Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0)));
  for (int k = 1; k <= 1000; ++k) own.add(k * 0.01, Eigen::Vector3d(1, 0, 0));
  EXPECT_LE(own.size(), 52u);                             // 0.5 s at 100 Hz, plus the ends
  EXPECT_NEAR(own.displacementAt(10.0).x(), 10.0, 1e-9);  // forgetting keeps the sum
}

TEST(OwnMotion, GroundFrameAddsOurDisplacement) {
  std::vector<ArmorMeasurement> m(2);
  m[0].position = {4, 0, 0};
  m[1].position = {3, 1, 0.1};
  toGroundFrame(m, Eigen::Vector3d(0, 0.5, 0));
  EXPECT_EQ(m[0].position, Eigen::Vector3d(4, 0.5, 0));
  EXPECT_EQ(m[1].position, Eigen::Vector3d(3, 1.5, 0.1));
}

// A target that moves at constant velocity in its own frame.
class LinearTarget : public TargetModel {
 public:
  std::vector<PredictedArmor> armorsAt(double t) const override {
    PredictedArmor a;
    a.position = centerAt(t);
    a.velocity = velocity;
    a.yaw = kPi;
    return {a};
  }
  Eigen::Vector3d centerAt(double t) const override { return start + t * velocity; }
  ArmorType armorType() const override { return ArmorType::Small; }
  Eigen::Vector3d start{4, 0, 0}, velocity{0, 1, 0};
};

TEST(MovingOriginTarget, SubtractsTheOriginCarriedAtItsVelocity) {
  const LinearTarget target;
  const MovingOriginTarget view(target, 2.0, Eigen::Vector3d(0, 0.5, 0), Eigen::Vector3d(1, 1, 0));
  const std::vector<PredictedArmor> armors = view.armorsAt(2.5);
  ASSERT_EQ(armors.size(), 1u);
  // Target at (4, 2.5, 0); origin 0.5 s on from (0, 0.5, 0) at (1, 1, 0): (0.5, 1, 0).
  EXPECT_LT((armors[0].position - Eigen::Vector3d(3.5, 1.5, 0)).norm(), 1e-12);
  EXPECT_LT((armors[0].velocity - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((view.centerAt(2.5) - Eigen::Vector3d(3.5, 1.5, 0)).norm(), 1e-12);
}

// ---- End to end: a standing plate, our chassis strafing 0.5 m at a 2 s period. ----

constexpr double kStrafeA = 0.5, kStrafeW = kPi;  // m, rad/s
const Eigen::Vector3d kPlate(4.0, 0.0, 0.1);      // world = n-frame axes, our start at 0

Eigen::Vector3d ourPosition(double t) { return {0, kStrafeA * std::sin(kStrafeW * t), 0}; }
Eigen::Vector3d ourVelocity(double t) {
  return {0, kStrafeA * kStrafeW * std::cos(kStrafeW * t), 0};
}

ArmorMeasurement relativeMeasurement(double t) {
  ArmorMeasurement m;
  m.t = t;
  m.position = kPlate - ourPosition(t);
  m.covariance = Eigen::Matrix3d::Identity() * 1e-4;
  m.yaw = kPi;
  return m;
}

// The displacement the still-air ballistics must cover for a shot decided at t that lands
// at t_hit: launched from where we are at t_shot, carrying our velocity then.
Eigen::Vector3d requiredAim(double t_shot, double t_hit) {
  return kPlate - ourPosition(t_shot) - ourVelocity(t_shot) * (t_hit - t_shot);
}

struct AimErrors {
  double compensated_max = 0, relative_max = 0;  // m
};

AimErrors strafeAimErrors() {
  AimParams aim_params;
  OwnMotion own(OwnMotionParams{2.0, 0.1});
  ArmorCvFilter ground, relative;
  AimController aim_ground(aim_params), aim_relative(aim_params);
  const double lead = aim_params.compute_latency + aim_params.command_latency;
  AimErrors e;
  for (int k = 0; k <= 600; ++k) {  // odometry at 200 Hz, frames at 100 Hz, 3 s
    const double t = k * 0.005;
    own.add(t, ourVelocity(t));
    if (k % 2 != 0) continue;
    std::vector<ArmorMeasurement> m{relativeMeasurement(t)};
    relative.update(t, m);
    toGroundFrame(m, own.displacementAt(t));
    ground.update(t, m);
    if (t < 1.0) continue;  // let both filters settle
    const MovingOriginTarget from_us(ground, t, own.displacementAt(t), own.velocityAt(t));
    const AimResult a = aim_ground.compute(from_us, t, 0.0, 0.0);
    const AimResult b = aim_relative.compute(relative, t, 0.0, 0.0);
    if (!a.valid || !b.valid) continue;
    const double t_shot = t + lead;
    e.compensated_max =
        std::max(e.compensated_max, (a.aim_point - requiredAim(t_shot, a.impact_time)).norm());
    e.relative_max =
        std::max(e.relative_max, (b.aim_point - requiredAim(t_shot, b.impact_time)).norm());
  }
  return e;
}

TEST(OwnMotionCompensation, StrafingChassisAimsWithinMillimetres) {
  const AimErrors e = strafeAimErrors();
  // What is left is our own acceleration during latency and flight (4.9 m/s^2 at the strafe's
  // ends, 7 ms + ~0.18 s: about 6 mm), which nobody can know from a velocity.
  EXPECT_LT(e.compensated_max, 0.008);
  // The same filter on relative positions lags our acceleration by decimetres.
  EXPECT_GT(e.relative_max, 5 * e.compensated_max);
  std::printf(
      "strafe 0.5 m / 2 s at 4 m: aim point error max %.1f mm compensated, %.1f mm "
      "relative\n",
      e.compensated_max * 1e3, e.relative_max * 1e3);
}

}  // namespace
}  // namespace tracker
