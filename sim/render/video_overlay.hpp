// Debug overlays for the gimbal camera video: ground-truth keypoints, detections, the
// estimator's predicted armors, the aim point and a HUD line.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "sim/sensors/ground_truth.hpp"
#include "tracker/estimation/camera_extrinsics.hpp"
#include "tracker/pipeline/tracker.hpp"

namespace sim {

struct HudInfo {
  double t = 0.0;
  int shots = 0;
  int hits = 0;
  std::string tracker;  // link name
};

class VideoOverlay {
 public:
  VideoOverlay(const tracker::CameraCalibration& calibration,
               const tracker::CameraExtrinsicsParams& extrinsics);
  // Draws on `image` (BGR) in place.
  void draw(cv::Mat& image, const FrameGroundTruth& truth, const tracker::FrameDiagnostics* diag,
            const HudInfo& hud) const;

 private:
  // Pixel of an n-frame point seen through the tracker's own attitude and extrinsics.
  bool projectNav(const Eigen::Vector3d& r_n, const Eigen::Quaterniond& q_nb,
                  cv::Point2f& px) const;

  tracker::CameraCalibration calibration_;
  tracker::CameraExtrinsics extrinsics_;
};

}  // namespace sim
