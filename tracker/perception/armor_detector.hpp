// Feature-point armor detector (seed section 2.1): light bars are paired into armors.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "tracker/core/types.hpp"
#include "tracker/perception/light_bar.hpp"

namespace tracker {

// Thresholds for pairing two light bars into one armor.
struct ArmorPairParams {
  double min_length_ratio = 0.6;  // shorter / longer bar
  // Dimmer / brighter bar peak: the two lights of a plate are alike, a bar's glow on the
  // sticker (or a floor reflection) is far dimmer than the bar.
  double min_peak_ratio = 0.6;
  double max_angle_diff_deg = 12.0;  // between the two bar axes
  // Angle of the line joining the bar centres from the perpendicular of the mean bar axis.
  // True plates: p99 26 deg on simulated labels (nearly edge-on plates), at most 8.5 deg on the
  // real ones; a plate's bar paired with a glow on the floor below the robot reads 35.
  double max_center_line_deviation_deg = 30.0;
  // Centre distance / mean bar length. Nominal (plate facing the camera): small 135/55 = 2.45,
  // large 230/55 = 4.18; yaw shortens it by cos(yaw), so small spans down to the minimum.
  double min_small_center_ratio = 1.0;
  double max_small_center_ratio = 3.2;  // above: large (a large plate yawed > 40 deg reads small)
  double max_large_center_ratio = 5.5;
};

struct DetectorParams {
  LightBarParams light_bar;
  ArmorPairParams pair;
};

// Finds armors of both colors in a BGR frame; the caller keeps the enemy color.
class ArmorDetector {
 public:
  explicit ArmorDetector(DetectorParams params = {});

  std::vector<ArmorDetection> detect(const cv::Mat& bgr);

  // The light bars of the last detect() call (for diagnostics and overlays).
  const std::vector<LightBar>& lightBars() const { return bars_; }
  const DetectorParams& params() const { return params_; }

 private:
  DetectorParams params_;
  LightBarFinder finder_;
  std::vector<LightBar> bars_;
};

// Pairs light bars into armors (exposed for tests): each bar joins at most one armor,
// best-scoring pairs first (parallel bars of equal length on a line across them), so a
// bar is not claimed by a pair straddling two plates, whose bars lean differently.
std::vector<ArmorDetection> pairLightBars(const std::vector<LightBar>& bars,
                                          const ArmorPairParams& params);

}  // namespace tracker
