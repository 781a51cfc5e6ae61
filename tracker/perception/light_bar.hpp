// Light-bar extraction: the first stage of the feature-point armor detector.
// A light bar is found as a bright blob of the binarised brightness image (max of B, G, R),
// accepted by its coarse geometry and color, and then refined to sub-pixel end points
// from the intensity profile along it, computed on a small ROI only.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "tracker/core/types.hpp"

namespace tracker {

// Every threshold of the light-bar stage. Defaults suit low-exposure frames (dark
// background, only lights stand out); normal-exposure cameras raise brightness_threshold.
struct LightBarParams {
  int brightness_threshold = 80;   // DN: a pixel is "lit" when max(B, G, R) exceeds this
  double min_area_px = 6.0;        // blob pixel area below this is noise
  double min_length_px = 4.0;      // bar length (rotated-rect long side) below this is noise
  double min_aspect_ratio = 1.6;   // length / width: rejects round lamps
  double max_aspect_ratio = 25.0;  // rejects long thin reflections and cables
  double max_tilt_deg = 40.0;      // bar axis from the image vertical: rejects wide lights
  // |sum B - sum R| / (sum B + sum R) over the bar and its halo: white lights stay below.
  double min_color_contrast = 0.15;
  // Pixels that count for the color sum: max channel above this fraction of the threshold
  // (so the colored halo around a saturated, white core counts too).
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

 private:
  cv::Rect binarise(const cv::Mat& bgr);

  LightBarParams params_;
  cv::Mat binary_;
  std::vector<std::vector<cv::Point>> contours_;
};

}  // namespace tracker
