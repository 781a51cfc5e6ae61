// Per-frame ground truth: every enemy armor's pose in the camera frame (both robots' when
// there are two), its four keypoints in (distorted) pixels, and whether the camera can see it.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "sim/sensors/camera_model.hpp"
#include "sim/world/world.hpp"
#include "tracker/core/types.hpp"

namespace sim {

struct ArmorGroundTruth {
  int id = 0;     // ArmorPlateState::id: unique over both enemy robots
  int robot = 0;  // 0: the first enemy, 1: the second (second_enemy)
  tracker::ArmorType type = tracker::ArmorType::Small;
  tracker::Color color = tracker::Color::Red;
  int number = -1;
  // Plate frame (robot_mjcf.hpp) -> camera frame (OpenCV axes); t_c is the plate centre.
  Eigen::Matrix3d R_c = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_c = Eigen::Vector3d::Zero();
  // Keypoints in tracker order (0 top of left bar, 1 bottom of left bar, 2 bottom of right
  // bar, 3 top of right bar), "left" as seen in the image; pixels include lens distortion.
  std::array<cv::Point2f, 4> keypoints;
  std::array<Eigen::Vector3d, 4> keypoints_c;  // same points in the camera frame
  bool mirrored = false;    // true when the plate's own left bar appears on the image right
  double distance = 0.0;    // m, camera to plate centre
  bool in_view = false;     // all keypoints in front of the camera and inside the image
  bool facing = false;      // the plate's front faces the camera
  bool unoccluded = false;  // rays from the camera reach every keypoint
  bool visible() const { return in_view && facing && unoccluded; }
};

struct FrameGroundTruth {
  double t = 0.0;  // s, simulation time of the state it describes
  Pose camera;     // camera pose in the world (OpenCV axes)
  std::vector<ArmorGroundTruth> armors;
};

// Ground truth of the world's current state seen through `camera` (its K and distortion).
FrameGroundTruth computeGroundTruth(const World& world, const CameraModel& camera);

}  // namespace sim
