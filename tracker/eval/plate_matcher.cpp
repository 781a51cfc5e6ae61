#include "tracker/eval/plate_matcher.hpp"

#include <algorithm>
#include <cmath>

namespace tracker::eval {

cv::Point2f detectionCenter(const ArmorDetection& d) {
  return 0.25f * (d.keypoints[0] + d.keypoints[1] + d.keypoints[2] + d.keypoints[3]);
}

std::vector<PlateMatch> matchPlates(const std::vector<LabelledPlate>& labels,
                                    const std::vector<ArmorDetection>& detections) {
  std::vector<PlateMatch> candidates;
  for (size_t l = 0; l < labels.size(); ++l) {
    const cv::Point2f c = labels[l].center();
    const float radius = 0.5f * labels[l].width();
    for (size_t d = 0; d < detections.size(); ++d) {
      const float dist = static_cast<float>(cv::norm(detectionCenter(detections[d]) - c));
      if (dist <= radius) candidates.push_back({static_cast<int>(l), static_cast<int>(d), dist});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const PlateMatch& a, const PlateMatch& b) {
                     return a.center_distance_px < b.center_distance_px;
                   });
  std::vector<bool> label_taken(labels.size(), false), detection_taken(detections.size(), false);
  std::vector<PlateMatch> matches;
  for (const PlateMatch& m : candidates) {
    if (label_taken[m.label] || detection_taken[m.detection]) continue;
    label_taken[m.label] = detection_taken[m.detection] = true;
    matches.push_back(m);
  }
  return matches;
}

std::array<double, 4> keypointErrorsPx(const LabelledPlate& label, const ArmorDetection& d) {
  std::array<double, 4> e{};
  for (size_t i = 0; i < 4; ++i) e[i] = cv::norm(d.keypoints[i] - label.corners[i]);
  return e;
}

}  // namespace tracker::eval
