// Light-bar extraction: the first stage of the feature-point armor detector.
// Lit pixels are found on the grey level (mean of B, G, R: a blue-lit floor or a colored
// wall is bright in one channel only) above a threshold taken from the frame's own
// statistics, so one setting serves dark low-exposure and bright normal-exposure cameras.
// Each lit blob is then cut at its own half height (between background and its peak),
// which keeps the bar's core and drops the glow around it, and bars merged by glow fall
// apart. Bars are accepted by the core's geometry and the color of the rim and halo around
// it, and refined to sub-pixel end points on a small ROI only.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "tracker/core/types.hpp"

namespace tracker {

// Every threshold of the light-bar stage. Levels are in DN of the grey level (mean of B, G, R).
struct LightBarParams {
  // 0: adaptive (below). > 0: a fixed threshold on max(B, G, R) instead, for a camera
  // whose exposure is known (the per-camera thresholds of older configs).
  int brightness_threshold = 0;
  // Adaptive lit threshold: the background level (this percentile of the grey level over a
  // sparse grid of the frame) plus lit_margin_dn, at least min_lit_level_dn, at most
  // max_lit_peak_fraction of the frame's brightest grey level (so bars stay lit when a lamp
  // or a bright wall pushes the percentile up).
  double background_percentile = 99.0;
  double lit_margin_dn = 30.0;
  double min_lit_level_dn = 30.0;
  double max_lit_peak_fraction = 0.85;
  // A blob's core: grey level above background + core_level * (blob peak - background).
  double core_level = 0.5;
  double min_area_px = 6.0;        // core pixel area below this is noise
  double min_length_px = 4.0;      // bar length (rotated-rect long side) below this is noise
  double min_aspect_ratio = 1.6;   // length / width of the core: rejects round lamps
  double max_aspect_ratio = 25.0;  // rejects long thin reflections and cables
  double max_tilt_deg = 40.0;      // bar axis from the image vertical: rejects wide lights
  // |sum B - sum R| / (sum B + sum R) over the colored (not white) pixels of the core, its rim
  // and its halo: white lights stay below.
  double min_color_contrast = 0.15;
  // Pixels that count for the color sum: max(B, G, R) above this fraction of the lit level.
  double color_pixel_fraction = 0.5;
  // A bar is measured on its saturated core (the middle of B, G, R: bright in at least two
  // channels, so the single-color glow around it drops out) when the core's brightest
  // pixel reaches this fraction of the brightest max(B, G, R); else on max(B, G, R).
  double saturated_core_ratio = 0.6;
  bool refine_subpixel = true;  // false: end points from the rotated rect only
};

// One light bar. top/bottom are the ends of its centreline (top = smaller image y).
struct LightBar {
  cv::Point2f top;
  cv::Point2f bottom;
  cv::Point2f center;
  float length_px = 0.f;
  float width_px = 0.f;
  float tilt_deg = 0.f;  // signed angle of the axis from the image vertical, top to the right > 0
  Color color = Color::Red;
  float color_contrast = 0.f;  // (sum B - sum R) / (sum B + sum R): > 0 blue, < 0 red
};

// Unit vector along a bar, pointing from top to bottom.
cv::Point2f barAxis(const LightBar& bar);

// Finds the light bars of a BGR (CV_8UC3) frame. Scratch buffers are kept between calls
// so that a steady stream of same-sized frames does not allocate.
class LightBarFinder {
 public:
  explicit LightBarFinder(LightBarParams params = {});

  std::vector<LightBar> find(const cv::Mat& bgr);

  const LightBarParams& params() const { return params_; }
  // The lit threshold of the last find() call, in DN of its pixel measure (grey level when
  // adaptive, max(B, G, R) when fixed), and the background level it was taken from.
  int litLevel() const { return lit_level_; }
  int backgroundLevel() const { return background_level_; }

 private:
  void chooseLitLevel(const cv::Mat& bgr);
  cv::Rect binarise(const cv::Mat& bgr);
  void coresOf(const cv::Mat& bgr, const std::vector<cv::Point>& blob);
  void addBar(const cv::Mat& bgr, const std::vector<cv::Point>& core,
              std::vector<LightBar>& bars) const;

  LightBarParams params_;
  int lit_level_ = 0;
  int background_level_ = 0;
  cv::Mat binary_;
  cv::Mat core_binary_;
  std::vector<std::vector<cv::Point>> contours_;
  std::vector<std::vector<cv::Point>> core_contours_;
  std::vector<std::vector<cv::Point>> cores_;
};

}  // namespace tracker
