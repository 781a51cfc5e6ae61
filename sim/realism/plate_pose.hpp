// The 3-D pose of a labelled plate from its four light-bar tips (PnP), in the plate frame
// the labels imply: origin at the plate centre on the bars' front faces, x to the right bar,
// y down along the bars, z into the plate (away from a camera that sees its front).
#pragma once

#include <array>

#include <opencv2/core.hpp>

#include "tracker/core/types.hpp"

namespace sim::realism {

// The rules give the sticker the armor size: the hero (1) and the large base plate are
// large, every other number small. sjtu4pt sticker index (0 sentry, 1-5, 6 outpost, 7 base,
// 8 base-large).
tracker::ArmorType armorTypeForSticker(int sticker);

// Bar tips in the plate frame (m), label order TL, BL, BR, TR.
std::array<cv::Point3d, 4> plateTips(tracker::ArmorType type);

struct PlatePose {
  cv::Matx33d R;                 // plate frame -> camera frame (OpenCV axes)
  cv::Vec3d t;                   // plate centre in the camera frame, m
  double reprojection_px = 0.0;  // RMS over the four tips
  double distance() const { return cv::norm(t); }
  // Angle between the plate's outward normal (-z) and the line of sight to it, rad.
  double viewAngle() const;
};

// IPPE (planar PnP). `corners` px, TL, BL, BR, TR.
PlatePose solvePlatePose(const std::array<cv::Point2f, 4>& corners, tracker::ArmorType type,
                         const cv::Matx33d& K, const cv::Mat& distortion);

// Projection of plate-frame points through `pose` and K (no distortion), px.
std::array<cv::Point2d, 4> projectTips(const PlatePose& pose, tracker::ArmorType type,
                                       const cv::Matx33d& K);

}  // namespace sim::realism
