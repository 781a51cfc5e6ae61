#include "sim/render/video_overlay.hpp"

#include <fmt/format.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace sim {

namespace {

const cv::Scalar kTruthColor(0, 255, 0);        // green
const cv::Scalar kDetectionColor(255, 255, 0);  // cyan
const cv::Scalar kPredictedColor(255, 0, 255);  // magenta
const cv::Scalar kAimColor(0, 0, 255);          // red
const cv::Scalar kHudColor(255, 255, 255);

void drawQuad(cv::Mat& image, const std::array<cv::Point2f, 4>& k, const cv::Scalar& color) {
  for (int i = 0; i < 4; ++i) cv::line(image, k[i], k[(i + 1) % 4], color, 1, cv::LINE_AA);
}

}  // namespace

VideoOverlay::VideoOverlay(const tracker::CameraCalibration& calibration,
                           const tracker::CameraExtrinsicsParams& extrinsics)
    : calibration_(calibration), extrinsics_(extrinsics) {}

bool VideoOverlay::projectNav(const Eigen::Vector3d& r_n, const Eigen::Quaterniond& q_nb,
                              cv::Point2f& px) const {
  const Eigen::Vector3d r_c = extrinsics_.bodyToCamera(q_nb.conjugate() * r_n);
  if (r_c.z() <= 0.05) return false;
  std::vector<cv::Point3d> object{{r_c.x(), r_c.y(), r_c.z()}};
  std::vector<cv::Point2d> image;
  const cv::Mat dist(1, 5, CV_64F, const_cast<double*>(calibration_.dist.data()));
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(calibration_.K), dist,
                    image);
  px = image[0];
  return true;
}

void VideoOverlay::draw(cv::Mat& image, const FrameGroundTruth& truth,
                        const tracker::FrameDiagnostics* diag, const HudInfo& hud) const {
  for (const ArmorGroundTruth& a : truth.armors) {
    if (!a.visible()) continue;
    for (const cv::Point2f& p : a.keypoints) cv::circle(image, p, 3, kTruthColor, 1, cv::LINE_AA);
  }
  std::string state = "no tracker";
  if (diag) {
    state = tracker::toString(diag->state);
    for (const tracker::ArmorDetection& d : diag->detections)
      drawQuad(image, d.keypoints, kDetectionColor);
    if (diag->attitude_valid) {
      for (const tracker::PredictedArmor& p : diag->predicted) {
        cv::Point2f px;
        if (projectNav(p.position, diag->q_nb, px))
          cv::circle(image, px, 6, kPredictedColor, 2, cv::LINE_AA);
      }
      cv::Point2f aim_px;
      if (diag->aim && diag->aim->valid && projectNav(diag->aim->aim_point, diag->q_nb, aim_px))
        cv::drawMarker(image, aim_px, kAimColor, cv::MARKER_CROSS, 24, 2);
    }
  }
  const std::string text = fmt::format("t {:6.3f} s  {}  {}  shots {}  hits {}", hud.t, hud.tracker,
                                       state, hud.shots, hud.hits);
  cv::putText(image, text, {12, 32}, cv::FONT_HERSHEY_SIMPLEX, 0.9, kHudColor, 2, cv::LINE_AA);
}

}  // namespace sim
