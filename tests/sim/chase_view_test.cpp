// The chase camera of the video: it frames both robots where its own pose and fovy project
// them, shows projectiles in flight as tracers and flashes a plate that was just hit; and it
// leaves the gimbal camera's renders untouched.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/plant/projectile_field.hpp"
#include "sim/render/chase_view.hpp"
#include "sim/render/egl_context.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/render/side_by_side.hpp"
#include "sim/world/robot_mjcf.hpp"
#include "sim/world/world.hpp"

namespace sim {
namespace {

const cv::Size kViewSize(320, 256);

Scenario smallScene() {
  Scenario s;
  s.camera.width = kViewSize.width;
  s.camera.height = kViewSize.height;
  s.enemy.position = {3.5, 0.4};
  s.enemy.yaw = M_PI + std::atan2(0.4, 3.5);  // armor 0 faces our robot
  s.enemy.spin = {SpinProfile::Kind::Constant, 0.0};
  return s;
}

const EglContext& context() {
  static const EglContext ctx;
  return ctx;
}

Eigen::Vector3d geomPosition(const World& world, const char* name) {
  const int id = mj_name2id(world.model(), mjOBJ_GEOM, name);
  EXPECT_GE(id, 0) << name;
  const mjtNum* p = world.data()->geom_xpos + 3 * id;
  return {p[0], p[1], p[2]};
}

bool inside(const cv::Point2d& px, cv::Size size, double margin) {
  return px.x >= margin && px.y >= margin && px.x <= size.width - margin &&
         px.y <= size.height - margin;
}

int absDiff(const cv::Vec3b& a, const cv::Vec3b& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

bool isTracer(const cv::Vec3b& bgr) {
  return bgr[1] >= 200 && bgr[1] - bgr[2] >= 60 && bgr[1] - bgr[0] >= 60;
}
bool isFlash(const cv::Vec3b& bgr) { return bgr[2] >= 220 && bgr[1] >= 220 && bgr[0] <= 150; }

// Pixels within `radius` of `px` that satisfy `test`.
int countNear(const cv::Mat& image, const cv::Point2d& px, int radius,
              const std::function<bool(const cv::Vec3b&)>& test) {
  int n = 0;
  const int u0 = static_cast<int>(std::floor(px.x)), v0 = static_cast<int>(std::floor(px.y));
  for (int dv = -radius; dv <= radius; ++dv)
    for (int du = -radius; du <= radius; ++du) {
      const int u = u0 + du, v = v0 + dv;
      if (du * du + dv * dv > radius * radius || u < 0 || v < 0 || u >= image.cols ||
          v >= image.rows)
        continue;
      if (test(image.at<cv::Vec3b>(v, u))) ++n;
    }
  return n;
}

int countAll(const cv::Mat& image, const std::function<bool(const cv::Vec3b&)>& test) {
  int n = 0;
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.cols; ++u) n += test(image.at<cv::Vec3b>(v, u)) ? 1 : 0;
  return n;
}

// Steps field and world together, as the runner does.
void stepBoth(World& world, ProjectileField& field, int steps) {
  for (int i = 0; i < steps; ++i) {
    if (field.inFlight() > 0) field.step(world.time(), world.timestep(), world.armorPlates());
    world.step();
  }
}

// A small scene with its renderer, chase view and (empty) projectile field.
class ChaseViewScene : public ::testing::Test {
 protected:
  void launchFromMuzzle() {
    const Pose muzzle = world.muzzlePose();
    field.launch(world.time(), muzzle.position, 23.0 * muzzle.R.col(0));
  }

  const Scenario s = smallScene();
  World world{s};
  OffscreenRenderer renderer{world, context()};
  const ChaseView chase{world, kViewSize};
  ProjectileField field{world, s.shooter.drag_k};
};

TEST_F(ChaseViewScene, FramesBothRobotsWhereItsPoseProjectsThem) {
  const ProjectileField& none = field;
  const ChaseCameraPose pose = chase.pose(world);
  cv::Mat full;
  chase.render(world, none, renderer, full);
  ASSERT_EQ(full.size(), kViewSize);

  struct Robot {
    const char* geom;
    int group;
  };
  for (const Robot robot :
       {Robot{"our_chassis", mjcf::kOurRobotGroup}, Robot{"enemy_chassis", mjcf::kEnemyGroup}}) {
    // The same view with this robot's geoms taken out of the scene: the background.
    cv::Mat background;
    const mjModel* m = world.model();
    chase.render(world, none, renderer, background, [&](mjvScene& scene) {
      int kept = 0;
      for (int i = 0; i < scene.ngeom; ++i) {
        const mjvGeom& g = scene.geoms[i];
        if (g.objtype == mjOBJ_GEOM && m->geom_group[g.objid] == robot.group) continue;
        scene.geoms[kept++] = g;
      }
      scene.ngeom = kept;
    });

    const Eigen::Vector3d truth = geomPosition(world, robot.geom);
    cv::Point2d px;
    ASSERT_TRUE(pose.project(truth, kViewSize, px)) << robot.geom;
    EXPECT_TRUE(inside(px, kViewSize, 0.1 * kViewSize.height)) << robot.geom << " at " << px;
    // The robot covers its projected centre: >= 30 of 765 summed BGR levels off the background.
    const int u = static_cast<int>(std::floor(px.x)), v = static_cast<int>(std::floor(px.y));
    const int diff = absDiff(full.at<cv::Vec3b>(v, u), background.at<cv::Vec3b>(v, u));
    EXPECT_GE(diff, 30) << robot.geom << " at " << px;

    // Where the robot changes the image: its centroid sits on the projected centre.
    cv::Mat changed(kViewSize, CV_8U, cv::Scalar(0));
    for (int y = 0; y < full.rows; ++y)
      for (int x = 0; x < full.cols; ++x)
        changed.at<uchar>(y, x) =
            absDiff(full.at<cv::Vec3b>(y, x), background.at<cv::Vec3b>(y, x)) >= 30 ? 255 : 0;
    const cv::Moments mo = cv::moments(changed, true);
    ASSERT_GT(mo.m00, 50) << robot.geom;
    const cv::Point2d centroid(mo.m10 / mo.m00, mo.m01 / mo.m00);
    std::printf(
        "%s: projected (%.1f, %.1f), changed-pixel centroid (%.1f, %.1f), %d px, centre diff %d\n",
        robot.geom, px.x, px.y, centroid.x, centroid.y, static_cast<int>(mo.m00), diff);
    EXPECT_LT(cv::norm(centroid - px), 12.0) << robot.geom;
  }
}

TEST_F(ChaseViewScene, AProjectileInFlightShowsAsATracer) {
  launchFromMuzzle();
  stepBoth(world, field, 60);  // 60 ms: about 1.4 m out, still in flight
  ASSERT_EQ(field.inFlight(), 1u);
  const ProjectileTrack track = field.tracks().at(0);
  ASSERT_GE(track.trail.size(), 10u);

  const ChaseCameraPose pose = chase.pose(world);
  cv::Mat with, without;
  chase.render(world, field, renderer, with);
  const ProjectileField empty(world, s.shooter.drag_k);
  chase.render(world, empty, renderer, without);

  // Head and a point of the trail 30 ms back: tracer colour (G >= 200 and G exceeding R
  // and B by >= 60) within 3 px of where the pose projects them.
  const Eigen::Vector3d points[2] = {track.position, track.trail[track.trail.size() - 10]};
  for (const Eigen::Vector3d& p : points) {
    cv::Point2d px;
    ASSERT_TRUE(pose.project(p, kViewSize, px));
    ASSERT_TRUE(inside(px, kViewSize, 3));
    EXPECT_GE(countNear(with, px, 3, isTracer), 1) << "at " << px;
    EXPECT_EQ(countNear(without, px, 3, isTracer), 0) << "at " << px;
  }
  std::printf("tracer pixels: %d with the projectile, %d without\n", countAll(with, isTracer),
              countAll(without, isTracer));
  EXPECT_GE(countAll(with, isTracer), 10);
  EXPECT_EQ(countAll(without, isTracer), 0);
}

TEST_F(ChaseViewScene, AHitFlashesOnThePlateAndIsGoneHalfASecondLater) {
  const ArmorPlateState plate = world.armorPlates().at(0);
  field.launch(world.time(), plate.center + 0.3 * plate.normal, -23.0 * plate.normal);
  for (int i = 0; i < 50 && field.inFlight() > 0; ++i) stepBoth(world, field, 1);
  ASSERT_EQ(field.outcomes().size(), 1u);
  const ShotOutcome hit = field.outcomes()[0];
  ASSERT_TRUE(hit.hit);
  ASSERT_EQ(hit.plate, 0);
  ASSERT_NEAR(world.time(), hit.t_end, 1e-9);

  cv::Mat now, later;
  chase.render(world, field, renderer, now);
  cv::Point2d px;
  ASSERT_TRUE(chase.pose(world).project(world.armorPlates().at(0).center, kViewSize, px));
  ASSERT_TRUE(inside(px, kViewSize, 3));
  // Flash colour (R, G >= 220, B <= 150): all pixels within 2 px of the plate's centre.
  const int near_now = countNear(now, px, 2, isFlash);
  std::printf("flash pixels within 2 px of the plate centre: %d of 13; in the image: %d\n",
              near_now, countAll(now, isFlash));
  EXPECT_EQ(near_now, 13);

  stepBoth(world, field, 500);  // 0.5 s later
  chase.render(world, field, renderer, later);
  ASSERT_TRUE(chase.pose(world).project(world.armorPlates().at(0).center, kViewSize, px));
  EXPECT_EQ(countNear(later, px, 6, isFlash), 0);
  EXPECT_EQ(countAll(later, isFlash), 0);
}

TEST_F(ChaseViewScene, LeavesTheGimbalCameraRenderUntouched) {
  launchFromMuzzle();
  stepBoth(world, field, 20);
  const cv::Mat before = renderer.render(world);
  cv::Mat chase_a, chase_b;
  chase.render(world, field, renderer, chase_a);
  const cv::Mat after = renderer.render(world);
  chase.render(world, field, renderer, chase_b);
  EXPECT_EQ(cv::norm(before, after, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(chase_a, chase_b, cv::NORM_INF), 0.0);
}

TEST(ChaseView, RejectsViewsThatDoNotFit) {
  const Scenario s = smallScene();
  World world(s);
  EXPECT_THROW(ChaseView(world, cv::Size(322, 256)),
               std::invalid_argument);  // width not a multiple of 4
  EXPECT_THROW(ChaseView(world, cv::Size(8, 256)), std::invalid_argument);
  OffscreenRenderer renderer(world, context());
  const ChaseView too_big(world, cv::Size(640, 256));
  const ProjectileField none(world, s.shooter.drag_k);
  cv::Mat out;
  EXPECT_THROW(too_big.render(world, none, renderer, out), std::invalid_argument);
  EXPECT_EQ(ChaseView::fitting(cv::Size(1438, 1080)), cv::Size(1436, 1080));
}

TEST(SideBySide, ComposesBothViewsAtOneEvenSize) {
  const cv::Mat left(101, 160, CV_8UC3, cv::Scalar(0, 0, 200)),
      right(50, 80, CV_8UC3, cv::Scalar(200, 0, 0));
  cv::Mat out;
  composeSideBySide(left, "gimbal camera", right, "chase camera", out);
  // Right scaled to 101 rows: 80 * 101 / 50 = 161.6 -> 162 wide; 160 + 162 = 322; 101 -> 102.
  EXPECT_EQ(out.size(), cv::Size(322, 102));
  EXPECT_EQ(sideBySideSize(left.size(), right.size()), out.size());
  EXPECT_EQ(out.at<cv::Vec3b>(5, 150), cv::Vec3b(0, 0, 200));  // left, away from the label
  EXPECT_EQ(out.at<cv::Vec3b>(5, 170), cv::Vec3b(200, 0, 0));  // right
  EXPECT_EQ(out.at<cv::Vec3b>(101, 100), cv::Vec3b(0, 0, 0));  // padding row
  EXPECT_THROW(composeSideBySide(left, "a", cv::Mat(10, 10, CV_8UC1), "b", out),
               std::invalid_argument);
}

}  // namespace
}  // namespace sim
