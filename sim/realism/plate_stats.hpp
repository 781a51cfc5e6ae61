// Per-plate statistics of a camera image around a labelled plate, computed the same way on a
// real frame and on its simulated twin (same corners, same window), so their ratio says how
// far the simulator's light bars, halo, background and sticker are from the real camera's.
//
// Brightness V = max(B, G, R), as the detector thresholds it. Per bar (the label's tips give
// its axis and length L):
//   lit region     the 8-connected component of V > threshold nearest the bar's midpoint;
//   lit_aspect     its minAreaRect long / short side, + 1 px each (pixel extents; the
//                  detector's length/width);
//   saturated      share of its pixels with V >= 250;
//   halo_fwhm      full width at half maximum of V across the bar (mean over the middle half
//                  of its length, above the background level), divided by L;
//   core_own       own-colour share c/(B+G+R) of the mean colour of its brightest 10 %;
//   rim_own        the same for the 2-px ring just outside the lit region;
//   bar_mean_dn    mean V over the lit region.
// Per plate: the two bars' means, and
//   background_dn  median grey (B+G+R)/3 of the window outside the plate (plate outline
//                  projected from the label's pose, plus 2 cm);
//   sticker_contrast (p95 - p5) / (p95 + p5) of grey over the middle of the sticker
//                  (70 x 90 mm, clear of the bars).
// The window: a square of twice the bar spacing (px) around the plate centre.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tracker/core/types.hpp"

namespace sim::realism {

constexpr double kSaturatedDn = 250.0;

struct PlateStats {
  // NaN where it cannot be measured (a bar below the threshold, a window off the image).
  double lit_aspect, saturated, halo_fwhm, core_own, rim_own, bar_mean_dn, background_dn,
      sticker_contrast;
};

// Names in the order of values(); the table and realism.json use them.
const std::vector<std::string>& statNames();
std::vector<double> values(const PlateStats& s);

struct StatsInput {
  std::array<cv::Point2f, 4> corners;  // px: TL, BL, BR, TR bar tips
  tracker::Color color = tracker::Color::Blue;
  tracker::ArmorType type = tracker::ArmorType::Small;
  int threshold = 80;  // DN: the detector's brightness threshold
};

PlateStats measurePlate(const cv::Mat& bgr, const StatsInput& in);

// The statistics' window (clipped to the image), for crops and contact sheets.
cv::Rect plateWindow(const std::array<cv::Point2f, 4>& corners, cv::Size image_size);

// One bar's lit region in `value` (CV_8U): the component nearest `mid` (within `reach` px),
// empty when none. Exposed for tests.
std::vector<cv::Point> litRegion(const cv::Mat& value, int threshold, cv::Point2f mid, float reach);
// FWHM (px) of the profile above `background`, around its maximum; NaN if it has no peak.
double fwhm(const std::vector<double>& profile, double step_px, double background);

}  // namespace sim::realism
