#include "tracker/perception/armor_detector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "tracker/core/angles.hpp"

namespace tracker {
namespace {

struct PairCandidate {
  int left;
  int right;
  double center_distance_px;
  ArmorDetection armor;
};

double angleBetweenDeg(cv::Point2f a, cv::Point2f b) {
  const double c = std::clamp(static_cast<double>(a.x * b.x + a.y * b.y), -1.0, 1.0);
  return std::acos(std::abs(c)) * kRadToDeg;  // bar axes are undirected
}

std::array<cv::Point2f, 4> keypointsOf(const LightBar& left, const LightBar& right) {
  return {left.top, left.bottom, right.bottom, right.top};
}

double peakRatio(const LightBar& a, const LightBar& b) {
  const int hi = std::max(a.peak_dn, b.peak_dn);
  return hi > 0 ? static_cast<double>(std::min(a.peak_dn, b.peak_dn)) / hi : 1.0;
}

// True when another bar that could pair (at least p's length and peak ratios of the
// shorter and dimmer of bars a and b) has its centre inside the armor's quadrilateral: a
// real plate has only its number between its bars, while a pair taken across plates
// encloses a bar of theirs. Shorter or dimmer pieces inside are the bars' glow on the
// sticker, not bars.
bool containsOtherBar(const std::vector<LightBar>& bars, int a, int b,
                      const std::array<cv::Point2f, 4>& quad, const ArmorPairParams& p) {
  const std::vector<cv::Point2f> contour(quad.begin(), quad.end());
  const double min_length = p.min_length_ratio * std::min(bars[a].length_px, bars[b].length_px);
  const double min_peak = p.min_peak_ratio * std::min(bars[a].peak_dn, bars[b].peak_dn);
  for (int k = 0; k < static_cast<int>(bars.size()); ++k) {
    if (k == a || k == b || bars[k].length_px < min_length || bars[k].peak_dn < min_peak) continue;
    if (cv::pointPolygonTest(contour, bars[k].center, false) >= 0) return true;
  }
  return false;
}

// Geometric tests for bars i and j; fills `candidate` when they form an armor.
bool tryPair(const std::vector<LightBar>& bars, int i, int j, const ArmorPairParams& p,
             PairCandidate& candidate) {
  const LightBar& bi = bars[i];
  const LightBar& bj = bars[j];
  if (bi.color != bj.color) return false;
  const double length_ratio =
      std::min(bi.length_px, bj.length_px) / std::max(bi.length_px, bj.length_px);
  if (length_ratio < p.min_length_ratio || peakRatio(bi, bj) < p.min_peak_ratio) return false;
  const cv::Point2f ai = barAxis(bi), aj = barAxis(bj);
  const double angle_diff = angleBetweenDeg(ai, aj);
  if (angle_diff > p.max_angle_diff_deg) return false;

  const cv::Point2f mean_axis = ai + aj;  // both point downwards
  const cv::Point2f across(-mean_axis.y, mean_axis.x);
  const cv::Point2f joint = bj.center - bi.center;
  const double distance = std::hypot(joint.x, joint.y);
  const double deviation = angleBetweenDeg(joint / static_cast<float>(distance),
                                           across / std::hypot(across.x, across.y));
  if (deviation > p.max_center_line_deviation_deg) return false;

  const double ratio = distance / (0.5 * (bi.length_px + bj.length_px));
  if (ratio < p.min_small_center_ratio || ratio > p.max_large_center_ratio) return false;

  const bool i_is_left = bi.center.x < bj.center.x;
  const LightBar& left = i_is_left ? bi : bj;
  const LightBar& right = i_is_left ? bj : bi;
  candidate.left = i_is_left ? i : j;
  candidate.right = i_is_left ? j : i;
  candidate.center_distance_px = distance;
  candidate.armor.keypoints = keypointsOf(left, right);
  if (containsOtherBar(bars, i, j, candidate.armor.keypoints, p)) return false;
  candidate.armor.color = bi.color;
  candidate.armor.type = ratio < p.max_small_center_ratio ? ArmorType::Small : ArmorType::Large;
  // Confidence: how far each test is from its limit, averaged.
  const double length_score = (length_ratio - p.min_length_ratio) / (1.0 - p.min_length_ratio);
  const double angle_score = 1.0 - angle_diff / p.max_angle_diff_deg;
  const double line_score = 1.0 - deviation / p.max_center_line_deviation_deg;
  candidate.armor.confidence =
      static_cast<float>(std::clamp((length_score + angle_score + line_score) / 3.0, 0.0, 1.0));
  return true;
}

}  // namespace

std::vector<ArmorDetection> pairLightBars(const std::vector<LightBar>& bars,
                                          const ArmorPairParams& params) {
  std::vector<PairCandidate> candidates;
  const int n = static_cast<int>(bars.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      PairCandidate c;
      if (tryPair(bars, i, j, params, c)) candidates.push_back(c);
    }
  }
  // Best-scoring pairs claim their bars first; ties go to the tighter pair.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const PairCandidate& a, const PairCandidate& b) {
                     if (a.armor.confidence != b.armor.confidence)
                       return a.armor.confidence > b.armor.confidence;
                     return a.center_distance_px < b.center_distance_px;
                   });
  std::vector<bool> used(bars.size(), false);
  std::vector<ArmorDetection> armors;
  for (const PairCandidate& c : candidates) {
    if (used[c.left] || used[c.right]) continue;
    used[c.left] = used[c.right] = true;
    armors.push_back(c.armor);
  }
  return armors;
}

ArmorDetector::ArmorDetector(DetectorParams params) : params_(params), finder_(params.light_bar) {
  const ArmorPairParams& p = params_.pair;
  if (p.min_length_ratio <= 0.0 || p.min_length_ratio >= 1.0)
    throw std::invalid_argument("ArmorPairParams.min_length_ratio must be in (0, 1)");
  if (p.min_peak_ratio < 0.0 || p.min_peak_ratio > 1.0)
    throw std::invalid_argument("ArmorPairParams.min_peak_ratio must be in [0, 1]");
  if (!(p.min_small_center_ratio < p.max_small_center_ratio &&
        p.max_small_center_ratio < p.max_large_center_ratio))
    throw std::invalid_argument(
        "ArmorPairParams: need min_small_center_ratio < max_small_center_ratio < "
        "max_large_center_ratio");
}

std::vector<ArmorDetection> ArmorDetector::detect(const cv::Mat& bgr) {
  bars_ = finder_.find(bgr);
  return pairLightBars(bars_, params_.pair);
}

}  // namespace tracker
