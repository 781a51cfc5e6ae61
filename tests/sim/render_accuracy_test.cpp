// Rendering accuracy: the light bars MuJoCo draws sit where the camera model (K and lens
// distortion) projects the ground-truth bar geometry. Plus ground-truth visibility.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sim/render/egl_context.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/sensors/camera_model.hpp"
#include "sim/sensors/ground_truth.hpp"
#include "sim/world/robot_mjcf.hpp"
#include "sim/world/world.hpp"

namespace sim {
namespace {

struct PoseCase {
  double distance;  // m, camera to armor 0
  double bearing;   // rad, direction of armor 0 from the camera (+: image left)
  double rel_yaw;   // rad, plate turned away from facing the camera
  double pitch;     // rad, gimbal pitch
  tracker::Color color;
};

const std::vector<PoseCase> kCases = {
    {2.0, 0.00, 0.0, -0.10, tracker::Color::Red},   {2.0, 0.22, 0.5, -0.05, tracker::Color::Blue},
    {2.5, -0.25, -0.6, 0.0, tracker::Color::Red},   {3.5, 0.10, 0.3, -0.02, tracker::Color::Blue},
    {3.5, -0.18, -0.8, -0.1, tracker::Color::Red},  {5.0, 0.25, -0.4, 0.05, tracker::Color::Red},
    {5.0, -0.05, 0.7, -0.05, tracker::Color::Blue}, {7.0, 0.00, 0.0, 0.0, tracker::Color::Red},
    {7.0, -0.28, 0.4, 0.03, tracker::Color::Blue},
};

const std::array<double, 5> kLensDistortion{-0.15, 0.06, 0.0012, -0.0008, 0.0};

Scenario sceneFor(const PoseCase& c, const std::array<double, 5>& distortion) {
  Scenario s;
  s.camera.model = CameraSpec::Model::Simple;  // bar positions in a plain render
  s.camera.read_noise = 0.0;
  s.camera.distortion = distortion;
  s.enemy.spin = {SpinProfile::Kind::Constant, 0.0};
  s.enemy.color = c.color;
  const Eigen::Vector2d camera_xy(s.camera.offset.x(), 0.0);
  const Eigen::Vector2d dir(std::cos(c.bearing), std::sin(c.bearing));
  s.enemy.position = camera_xy + (c.distance + s.enemy.r1) * dir;
  s.enemy.yaw = c.bearing + M_PI + c.rel_yaw;  // armor 0's normal points back at the camera
  s.gimbal.pitch = c.pitch;
  return s;
}

// Intensity-weighted centroid of the bright blob at (or next to) the predicted pixel.
bool blobCentroid(const cv::Mat& channel, const cv::Point2d& predicted, cv::Point2d* centroid,
                  int* area) {
  constexpr int kThreshold = 160;
  cv::Mat mask = channel > kThreshold, labels, stats, centroids;
  cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int label = 0;
  double best = 1e9;
  const int u0 = static_cast<int>(std::lround(predicted.x)),
            v0 = static_cast<int>(std::lround(predicted.y));
  for (int dv = -3; dv <= 3; ++dv) {
    for (int du = -3; du <= 3; ++du) {
      const int u = u0 + du, v = v0 + dv;
      if (u < 0 || v < 0 || u >= labels.cols || v >= labels.rows) continue;
      const int l = labels.at<int>(v, u);
      if (l > 0 && du * du + dv * dv < best) best = du * du + dv * dv, label = l;
    }
  }
  if (label == 0) return false;
  const cv::Rect box(stats.at<int>(label, cv::CC_STAT_LEFT), stats.at<int>(label, cv::CC_STAT_TOP),
                     stats.at<int>(label, cv::CC_STAT_WIDTH),
                     stats.at<int>(label, cv::CC_STAT_HEIGHT));
  double sw = 0, su = 0, sv = 0;
  for (int v = box.y; v < box.y + box.height; ++v) {
    for (int u = box.x; u < box.x + box.width; ++u) {
      if (labels.at<int>(v, u) != label) continue;
      const double w = channel.at<uchar>(v, u) - kThreshold;
      sw += w, su += w * u, sv += w * v;
    }
  }
  *centroid = {su / sw, sv / sw};
  *area = stats.at<int>(label, cv::CC_STAT_AREA);
  return true;
}

// Worst blob-vs-projection error (px) over all cases and both bars of armor 0.
double worstBarError(const std::array<double, 5>& distortion, const char* label) {
  const EglContext context;
  const CameraModel camera(sceneFor(kCases[0], distortion).camera);  // one lens for all poses
  double worst = 0.0;
  for (const PoseCase& c : kCases) {
    const Scenario s = sceneFor(c, distortion);
    World world(s);
    OffscreenRenderer renderer(world, context);
    std::mt19937_64 rng(1);
    const cv::Mat image = camera.expose(renderer.render(world), rng);
    const FrameGroundTruth truth = computeGroundTruth(world, camera);
    const ArmorGroundTruth& armor = truth.armors.at(0);
    EXPECT_TRUE(armor.visible()) << "case d=" << c.distance << " bearing=" << c.bearing;
    EXPECT_FALSE(armor.mirrored);
    cv::Mat channels[3];
    cv::split(image, channels);
    const cv::Mat& bar_channel = c.color == tracker::Color::Red ? channels[2] : channels[0];
    for (int bar = 0; bar < 2; ++bar) {
      const Eigen::Vector3d mid = (armor.keypoints_c[2 * bar] + armor.keypoints_c[2 * bar + 1]) / 2;
      const cv::Point2d predicted = camera.project({cv::Point3d(mid.x(), mid.y(), mid.z())})[0];
      cv::Point2d centroid;
      int area = 0;
      if (!blobCentroid(bar_channel, predicted, &centroid, &area)) {
        ADD_FAILURE() << "no light-bar blob near (" << predicted.x << ", " << predicted.y << ")";
        worst = std::max(worst, 1e9);
        continue;
      }
      const double error = cv::norm(centroid - predicted);
      worst = std::max(worst, error);
      std::printf(
          "%s d=%.1f bearing=%+.2f yaw=%+.1f bar %d: area %4d px, error %.3f px (%+.3f, %+.3f)\n",
          label, c.distance, c.bearing, c.rel_yaw, bar, area, error, centroid.x - predicted.x,
          centroid.y - predicted.y);
    }
  }
  return worst;
}

TEST(RenderAccuracy, LightBarsLandWhereKProjectsThem) {
  const double worst = worstBarError({0, 0, 0, 0, 0}, "pinhole");
  std::printf("worst light-bar centroid error without distortion: %.3f px\n", worst);
  EXPECT_LE(worst, 1.0);
}

TEST(RenderAccuracy, LightBarsLandWhereTheDistortedProjectionPutsThem) {
  const double worst = worstBarError(kLensDistortion, "distorted");
  std::printf("worst light-bar centroid error with distortion: %.3f px\n", worst);
  EXPECT_LE(worst, 1.0);
}

TEST(GroundTruth, KeypointsFollowFromThePlatePose) {
  const Scenario s = sceneFor({3.0, 0.1, 0.3, 0.0, tracker::Color::Red}, kLensDistortion);
  World world(s);
  const CameraModel camera(s.camera);
  const FrameGroundTruth truth = computeGroundTruth(world, camera);
  const ArmorGroundTruth& a = truth.armors.at(0);
  const PlateDimensions d = plateDimensions(a.type);
  const Eigen::Vector3d plate_points[4] = {{0, -d.bar_spacing / 2, d.bar_length / 2},
                                           {0, -d.bar_spacing / 2, -d.bar_length / 2},
                                           {0, d.bar_spacing / 2, -d.bar_length / 2},
                                           {0, d.bar_spacing / 2, d.bar_length / 2}};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d p = a.R_c * plate_points[k] + a.t_c;
    EXPECT_LT((p - a.keypoints_c[k]).norm(), 1e-12);
    const cv::Point2d px = camera.project({cv::Point3d(p.x(), p.y(), p.z())})[0];
    EXPECT_NEAR(px.x, a.keypoints[k].x, 1e-3);
    EXPECT_NEAR(px.y, a.keypoints[k].y, 1e-3);
  }
  EXPECT_NEAR(a.distance, 3.0, 0.05);
  EXPECT_LT(a.keypoints[0].y, a.keypoints[1].y);  // 0 is the top of the left bar
  EXPECT_LT(a.keypoints[0].x, a.keypoints[3].x);  // left bar on the image left
}

TEST(GroundTruth, BackPlatesAreNotFacingAndKeepImageLeftFirst) {
  Scenario s = sceneFor({3.0, 0.0, 0.0, 0.0, tracker::Color::Red}, {0, 0, 0, 0, 0});
  World world(s);
  const FrameGroundTruth truth = computeGroundTruth(world, CameraModel(s.camera));
  ASSERT_EQ(truth.armors.size(), 4u);
  EXPECT_TRUE(truth.armors[0].visible());
  EXPECT_FALSE(truth.armors[2].facing);  // the far side
  EXPECT_FALSE(truth.armors[2].visible());
  EXPECT_TRUE(truth.armors[2].mirrored);
  for (const ArmorGroundTruth& a : truth.armors) {
    if (a.in_view) {
      EXPECT_LT(a.keypoints[0].x, a.keypoints[3].x) << "armor " << a.id;
    }
  }
  // Side plates (90 degrees) are edge-on: not facing, or at most grazing.
  EXPECT_FALSE(truth.armors[1].visible() && truth.armors[3].visible());
}

TEST(GroundTruth, PlatesBehindTheFloorAreOccluded) {
  Scenario s = sceneFor({3.0, 0.0, 0.0, -0.15, tracker::Color::Red}, {0, 0, 0, 0, 0});
  s.enemy.armor_height = -0.2;  // sunk below the floor plane: facing and in view, but hidden
  World world(s);
  const ArmorGroundTruth a = computeGroundTruth(world, CameraModel(s.camera)).armors.at(0);
  EXPECT_TRUE(a.facing);
  EXPECT_TRUE(a.in_view);
  EXPECT_FALSE(a.unoccluded);
  EXPECT_FALSE(a.visible());
}

TEST(GroundTruth, PlatesOutsideTheFieldOfViewAreNotInView) {
  Scenario s = sceneFor({3.0, 0.0, 0.0, 0.0, tracker::Color::Red}, kLensDistortion);
  s.gimbal.yaw = 1.2;  // look far to the left of the enemy
  World world(s);
  const FrameGroundTruth truth = computeGroundTruth(world, CameraModel(s.camera));
  for (const ArmorGroundTruth& a : truth.armors) EXPECT_FALSE(a.in_view) << "armor " << a.id;
}

}  // namespace
}  // namespace sim
