// One-to-one matching of detections to labelled plates: a pair qualifies when the
// detection's centre lies within half the plate's width of the plate's centre; the closest
// qualifying pairs are taken first.
#pragma once

#include <vector>

#include "tracker/core/types.hpp"
#include "tracker/eval/plate_labels.hpp"

namespace tracker::eval {

struct PlateMatch {
  int label = -1;      // index into the labels
  int detection = -1;  // index into the detections
  float center_distance_px = 0.f;
};

cv::Point2f detectionCenter(const ArmorDetection& d);

std::vector<PlateMatch> matchPlates(const std::vector<LabelledPlate>& labels,
                                    const std::vector<ArmorDetection>& detections);

// Distance of each of the four keypoints to the label's corner of the same index.
std::array<double, 4> keypointErrorsPx(const LabelledPlate& label, const ArmorDetection& d);

}  // namespace tracker::eval
