// Light-bar extraction: the first stage of the feature-point armor detector.
// A light bar is a red or blue emitter far brighter than what lies around it, whatever the
// exposure. So a pixel is lit when its lit measure (lit_pixels.hpp) stands lit_margin_dn
// above the local background (a coarse map of the frame's own brightness) and above
// brightness_threshold. Each lit blob is then cut at its own height between that background
// and its peak, and each piece again at its own: the bar's core stays, its glow and a bright
// sticker, wall or lamp it touches drop away, and bars merged by glow fall apart. A core is
// accepted by its geometry and by the color of the rim and halo around it, and refined to
// sub-pixel end points on a small ROI only (docs/detector.md).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "tracker/core/types.hpp"
#include "tracker/perception/lit_blobs.hpp"

namespace tracker {

// Every threshold of the light-bar stage. One set serves low- and normal-exposure cameras.
struct LightBarParams {
  int brightness_threshold = 80;  // DN: a lit pixel's lit measure exceeds this at least
  // DN: ... and exceeds the local background (the darkest block mean of the lit measure in
  // the 3 x 3 blocks of 32 px around it) by this much, so a bright wall or a lit floor is not
  // lit. Seeds stand 1.5 margins above the local max(B, G, R).
  int lit_margin_dn = 60;
  // A blob is cut at background + core_level * (its peak - background) ...
  double core_level = 0.5;
  // ... and each piece of it again at this fraction of its own peak: the bar's core.
  double core_tip_level = 0.65;
  double min_area_px = 6.0;        // blob pixel area below this is noise
  double min_length_px = 4.0;      // bar length (rotated-rect long side) below this is noise
  double min_aspect_ratio = 1.6;   // length / width: rejects round lamps
  double max_aspect_ratio = 25.0;  // rejects long thin reflections and cables
  double max_tilt_deg = 40.0;      // bar axis from the image vertical: rejects wide lights
  // |sum B - sum R| / (sum B + sum R) over the bar and its rim: white lights stay below.
  // A white-cored bar or blob whose lit pixels stay below (a pink or bluish rim: the lens's
  // color fringes are both) is judged by its glow instead, with the same bound.
  double min_color_contrast = 0.15;
  // DN: the glow around a light is its pixels dimmer than lit but this far above the local
  // background's max(B, G, R).
  int glow_margin_dn = 8;
  // Pixels that count for the color sum: max channel above background + this fraction of
  // (lit threshold - background), so the colored halo around a white core counts too.
  double color_pixel_fraction = 0.5;
  // A bar is measured on its saturated core (the middle of B, G, R: bright in at least two
  // channels, so the single-color glow around it drops out) when the core's brightest
  // pixel reaches this fraction of the brightest max(B, G, R); else on max(B, G, R). A
  // clipped max(B, G, R) ends where the clipping ends, which moves with the exposure: 0.4
  // takes the middle channel of a red bar whose green leaks to half its clipped red.
  double saturated_core_ratio = 0.4;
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
  int peak_dn = 0;             // the brightest core measure of the blob it was cut from
};

// Unit vector along a bar, pointing from top to bottom.
cv::Point2f barAxis(const LightBar& bar);

// The local background of a frame (CV_8U, one pixel per block of 32 x 32 px) of three
// measures: the lit measure (lit_pixels.hpp), the middle of B, G, R and max(B, G, R).
struct LocalBackground {
  cv::Mat lit;
  cv::Mat middle;
  cv::Mat brightness;
};

// Finds the light bars of a BGR (CV_8UC3) frame. Scratch buffers are kept between calls
// so that a steady stream of same-sized frames does not allocate.
class LightBarFinder {
 public:
  explicit LightBarFinder(LightBarParams params = {});

  std::vector<LightBar> find(const cv::Mat& bgr);

  const LightBarParams& params() const { return params_; }

 private:
  void mapBackground(const cv::Mat& bgr);
  void clearLitMap(cv::Size size);
  cv::Rect binarise(const cv::Mat& bgr);

  LightBarParams params_;
  LocalBackground background_;
  cv::Mat block_max_;  // CV_8U, one pixel per block: its largest byte (blockMaxBytes32)
  cv::Mat binary_;
  cv::Mat written_blocks_;  // CV_8U, one pixel per block: 1 where binary_ may be nonzero
  cv::Mat core_measure_;    // coreMeasure (lit_pixels.hpp) where a block was lit, else 0
  LitBlobs blobs_;
  LitBlobs cores_;  // the cores of one blob's pieces, cut at their own height
};

}  // namespace tracker
