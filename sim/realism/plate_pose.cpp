#include "sim/realism/plate_pose.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>

namespace sim::realism {

tracker::ArmorType armorTypeForSticker(int sticker) {
  return (sticker == 1 || sticker == 8) ? tracker::ArmorType::Large : tracker::ArmorType::Small;
}

std::array<cv::Point3d, 4> plateTips(tracker::ArmorType type) {
  const tracker::ArmorGeometry& g = tracker::geometryOf(type);
  const double x = g.bar_spacing_m / 2, y = g.bar_length_m / 2;
  return {cv::Point3d(-x, -y, 0), cv::Point3d(-x, y, 0), cv::Point3d(x, y, 0),
          cv::Point3d(x, -y, 0)};
}

double PlatePose::viewAngle() const {
  const cv::Vec3d normal = R * cv::Vec3d(0, 0, -1);
  const cv::Vec3d to_camera = -t / cv::norm(t);
  return std::acos(std::clamp(normal.dot(to_camera), -1.0, 1.0));
}

PlatePose solvePlatePose(const std::array<cv::Point2f, 4>& corners, tracker::ArmorType type,
                         const cv::Matx33d& K, const cv::Mat& distortion) {
  const std::array<cv::Point3d, 4> tips = plateTips(type);
  const std::vector<cv::Point3d> object(tips.begin(), tips.end());
  const std::vector<cv::Point2d> image(corners.begin(), corners.end());
  cv::Mat rvec, tvec;
  cv::solvePnP(object, image, cv::Mat(K), distortion, rvec, tvec, false, cv::SOLVEPNP_IPPE);
  PlatePose pose;
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  pose.R = cv::Matx33d(reinterpret_cast<const double*>(R.data));
  pose.t = cv::Vec3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  std::vector<cv::Point2d> projected;
  cv::projectPoints(object, rvec, tvec, cv::Mat(K), distortion, projected);
  double sum = 0;
  for (size_t i = 0; i < 4; ++i) {
    const cv::Point2d d = projected[i] - image[i];
    sum += d.dot(d);
  }
  pose.reprojection_px = std::sqrt(sum / 4);
  return pose;
}

std::array<cv::Point2d, 4> projectTips(const PlatePose& pose, tracker::ArmorType type,
                                       const cv::Matx33d& K) {
  std::array<cv::Point2d, 4> out;
  const std::array<cv::Point3d, 4> tips = plateTips(type);
  for (size_t i = 0; i < 4; ++i) {
    const cv::Vec3d p = pose.R * cv::Vec3d(tips[i].x, tips[i].y, tips[i].z) + pose.t;
    const cv::Vec3d q = K * p;
    out[i] = {q[0] / q[2], q[1] / q[2]};
  }
  return out;
}

}  // namespace sim::realism
