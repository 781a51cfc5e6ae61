#include "sim/realism/plate_render.hpp"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "sim/render/offscreen_renderer.hpp"
#include "sim/sensors/camera_model.hpp"
#include "sim/world/world.hpp"

namespace sim::realism {

namespace {

RobotType robotTypeForSticker(int sticker) {
  switch (sticker) {
    case 1:
      return RobotType::Hero;
    case 6:
      return RobotType::Outpost;
    case 8:
      return RobotType::Balance;  // the simulator's other robot with large plates
    default:
      return RobotType::Infantry;
  }
}

// A still enemy whose plate 0 faces our side (world -x).
Scenario plateScenario(const Scenario& base, const Calibration& calibration,
                       const PlateToRender& plate) {
  Scenario s = base;
  s.camera = cameraFor(base.camera, calibration, plate.image_size);
  s.enemy.type = robotTypeForSticker(plate.sticker);
  s.enemy.color = plate.color;
  s.enemy.number = plate.sticker;
  s.enemy.yaw = M_PI;
  s.enemy.spin = SpinProfile{};  // constant, 0 rad/s
  s.enemy.translation = TranslationProfile{};
  return s;
}

// Moves the gimbal camera (kinematics already computed) so that plate 0 is at `pose` in it;
// returns the camera's height above the floor. Only the render reads cam_xpos / cam_xmat;
// nothing steps the physics afterwards.
double placeCamera(World& world, const PlatePose& pose) {
  const ArmorPlateState p = world.armorPlates().at(0);
  // The label's plate frame in the world: x left tip -> right tip, y down the bar, z = x * y.
  const Eigen::Vector3d ex = (p.keypoints[3] - p.keypoints[0]).normalized();
  const Eigen::Vector3d ey = (p.keypoints[1] - p.keypoints[0]).normalized();
  Eigen::Matrix3d R_wp;
  R_wp << ex, ey, ex.cross(ey);
  Eigen::Matrix3d R_cp;
  Eigen::Vector3d t_cp;
  for (int r = 0; r < 3; ++r) {
    t_cp(r) = pose.t[r];
    for (int c = 0; c < 3; ++c) R_cp(r, c) = pose.R(r, c);
  }
  const Eigen::Matrix3d R_wc = R_wp * R_cp.transpose();
  const Eigen::Vector3d position = p.center - R_wc * t_cp;
  // MuJoCo camera axes: x right, y up, looking along -z (OpenCV's y and z flipped).
  const Eigen::Matrix3d xmat = R_wc * Eigen::Vector3d(1, -1, -1).asDiagonal();
  mjData* d = world.mutableData();
  const int cam = world.cameraId();
  for (int r = 0; r < 3; ++r) {
    d->cam_xpos[3 * cam + r] = position(r);
    for (int c = 0; c < 3; ++c) d->cam_xmat[9 * cam + 3 * r + c] = xmat(r, c);
  }
  return position.z();
}

// A camera below the floor would see the plate through the floor plane (a plate seen from
// below, or one pitched down like the outpost's): raise the robot until it is above.
constexpr double kMinCameraHeight = 0.10;  // m

cv::Mat exposeStill(const CameraModel& camera, OffscreenRenderer& renderer, World& world,
                    std::mt19937_64& rng) {
  // A still scene: every sub-frame is the same render, lit and emitter pass alike.
  const cv::Mat lit = renderer.render(world);
  const std::vector<cv::Mat> subframes(static_cast<size_t>(camera.spec().blur_subframes), lit);
  std::vector<cv::Mat> emitters;
  if (camera.realistic() && renderer.hasEmitters()) {
    cv::Mat emit;
    renderer.renderEmitters(world.mutableData(), emit);
    emitters.assign(camera.emitterSubframeTimes(0.0).size(), emit);
  }
  return camera.expose(subframes, emitters, rng);
}

}  // namespace

CameraSpec cameraFor(const CameraSpec& base, const Calibration& calibration, cv::Size size) {
  const Calibration c = scaledTo(calibration, size);
  CameraSpec spec = base;
  spec.width = size.width;
  spec.height = size.height;
  spec.fovy_deg = 2.0 * std::atan(size.height / 2.0 / c.K(1, 1)) * 180.0 / M_PI;
  spec.distortion = {0, 0, 0, 0, 0};
  for (int i = 0; i < std::min(5, c.distortion.cols); ++i)
    spec.distortion[static_cast<size_t>(i)] = c.distortion.at<double>(0, i);
  return spec;
}

RenderedPlate renderPlate(const Scenario& base, const Calibration& calibration,
                          const PlateToRender& plate, const EglContext& context, uint64_t seed) {
  const Scenario scenario = plateScenario(base, calibration, plate);
  const CameraModel camera(scenario.camera);
  RenderedPlate out;
  out.K = camera.K();
  const tracker::ArmorType type = armorTypeForSticker(plate.sticker);
  cv::Mat dist(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) dist.at<double>(0, i) = scenario.camera.distortion[i];
  out.pose = solvePlatePose(plate.corners, type, out.K, dist);
  out.tips = projectTips(out.pose, type, out.K);
  auto world = std::make_unique<World>(scenario);
  const double height = placeCamera(*world, out.pose);
  if (height < kMinCameraHeight) {
    Scenario raised = scenario;
    raised.enemy.armor_height += kMinCameraHeight - height;
    world = std::make_unique<World>(raised);
    placeCamera(*world, out.pose);
  }
  World& w = *world;
  OffscreenRenderer renderer(w, context);
  std::mt19937_64 rng(seed);
  out.image = exposeStill(camera, renderer, w, rng);
  return out;
}

}  // namespace sim::realism
