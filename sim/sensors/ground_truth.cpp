#include "sim/sensors/ground_truth.hpp"

#include <cmath>

#include <mujoco/mujoco.h>

#include "sim/world/robot_mjcf.hpp"

namespace sim {
namespace {

// A keypoint is occluded when something other than its own plate lies on the ray from the
// camera before it. Our robot's geoms (group kOurRobotGroup) never block the camera.
bool rayReaches(const World& world, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                int own_body) {
  mjtByte groups[mjNGROUP] = {1, 1, 1, 1, 1, 1};
  groups[mjcf::kOurRobotGroup] = 0;
  const Eigen::Vector3d dir = to - from;
  const mjtNum pnt[3] = {from.x(), from.y(), from.z()};
  const mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
  int geom = -1;
  const mjtNum hit = mj_ray(world.model(), world.data(), pnt, vec, groups, 1, own_body, &geom);
  return hit < 0.0 || hit >= 1.0 - 1e-6;  // hit is in units of |dir|
}

}  // namespace

FrameGroundTruth computeGroundTruth(const World& world, const CameraModel& camera) {
  FrameGroundTruth frame;
  frame.t = world.time();
  frame.camera = world.cameraPose();
  const Eigen::Matrix3d R_cw = frame.camera.R.transpose();  // world -> camera
  const Eigen::Vector3d& cam_pos = frame.camera.position;
  const int width = camera.spec().width, height = camera.spec().height;
  const tracker::Color enemy_color = world.scenario().enemy.color;  // both robots wear it
  const double max_tan_x = 1.5 * (width / 2.0) / camera.K()(0, 0);
  const double max_tan_y = 1.5 * (height / 2.0) / camera.K()(1, 1);

  for (const ArmorPlateState& plate : world.armorPlates()) {
    ArmorGroundTruth gt;
    gt.id = plate.id;
    gt.robot = plate.robot;
    gt.type = plate.type;
    gt.color = enemy_color;
    gt.number = world.robotSpec(plate.robot).number;
    gt.R_c = R_cw * plate.R;
    gt.t_c = R_cw * (plate.center - cam_pos);
    gt.distance = gt.t_c.norm();
    gt.facing = plate.normal.dot(cam_pos - plate.center) > 0.0;

    std::vector<cv::Point3d> points;
    bool in_front = true;
    for (int k = 0; k < 4; ++k) {
      gt.keypoints_c[k] = R_cw * (plate.keypoints[k] - cam_pos);
      // The distortion polynomial is only meaningful near the field of view: points far
      // outside it count as out of view before projecting.
      const Eigen::Vector3d& q = gt.keypoints_c[k];
      in_front = in_front && q.z() > 0.01 && std::abs(q.x() / q.z()) < max_tan_x &&
                 std::abs(q.y() / q.z()) < max_tan_y;
      points.emplace_back(gt.keypoints_c[k].x(), gt.keypoints_c[k].y(), gt.keypoints_c[k].z());
    }
    const std::vector<cv::Point2d> pixels = camera.project(points);
    // Seen from behind, the plate's left bar is on the image right: swap bars so that
    // keypoints stay in image-left-first order.
    const double left_u = (pixels[0].x + pixels[1].x) / 2,
                 right_u = (pixels[2].x + pixels[3].x) / 2;
    gt.mirrored = in_front && left_u > right_u;
    static const int kSwap[4] = {3, 2, 1, 0};
    bool inside = in_front;
    for (int k = 0; k < 4; ++k) {
      const int src = gt.mirrored ? kSwap[k] : k;
      gt.keypoints[k] =
          cv::Point2f(static_cast<float>(pixels[src].x), static_cast<float>(pixels[src].y));
      if (gt.mirrored) gt.keypoints_c[k] = R_cw * (plate.keypoints[src] - cam_pos);
      inside = inside && pixels[src].x >= -0.5 && pixels[src].x <= width - 0.5 &&
               pixels[src].y >= -0.5 && pixels[src].y <= height - 0.5;
    }
    gt.in_view = inside;

    gt.unoccluded = true;
    for (int k = 0; k < 4 && gt.unoccluded; ++k) {
      gt.unoccluded = rayReaches(world, cam_pos, plate.keypoints[k], plate.body_id);
    }
    frame.armors.push_back(gt);
  }
  return frame;
}

}  // namespace sim
