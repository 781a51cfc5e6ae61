#include "tracker/perception/light_bar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>

#include "tracker/core/angles.hpp"
#include "tracker/perception/lit_blobs.hpp"
#include "tracker/perception/lit_pixels.hpp"

namespace tracker {
namespace {

// A bar before sub-pixel refinement: centre, unit axis (pointing down), extents.
struct CoarseBar {
  cv::Point2f center;
  cv::Point2f axis;
  float length_px;
  float width_px;
};

constexpr int kBlockPx = 32;  // background map and binarisation block

float dot(cv::Point2f a, cv::Point2f b) { return a.x * b.x + a.y * b.y; }
cv::Point2f normalOf(cv::Point2f axis) { return {-axis.y, axis.x}; }

CoarseBar coarseBarOf(const std::vector<cv::Point>& outline) {
  const cv::RotatedRect rr = cv::minAreaRect(outline);
  cv::Point2f corners[4];
  rr.points(corners);
  const cv::Point2f e01 = corners[1] - corners[0];
  const cv::Point2f e12 = corners[2] - corners[1];
  const float n01 = std::hypot(e01.x, e01.y), n12 = std::hypot(e12.x, e12.y);
  cv::Point2f axis = n01 >= n12 ? e01 : e12;
  const float norm = std::max(n01, n12);
  axis = norm > 0.f ? axis / norm : cv::Point2f(0.f, 1.f);
  if (axis.y < 0.f) axis = -axis;
  // The rectangle runs through pixel centres: the blob is one pixel larger each way.
  return {rr.center, axis, std::max(n01, n12) + 1.f, std::min(n01, n12) + 1.f};
}

double tiltDegOf(cv::Point2f axis_down) {
  return std::atan2(-axis_down.x, axis_down.y) * kRadToDeg;
}

// (B - R) / (B + R) of color sums: > 0 blue, < 0 red, 0 for none.
float contrastOf(const ColorSums& sums) {
  const double sum_b = static_cast<double>(sums.b), sum_r = static_cast<double>(sums.r);
  const double total = sum_b + sum_r;
  return total > 0.0 ? static_cast<float>((sum_b - sum_r) / total) : 0.f;
}

// The color contrast of the lit pixels of a box around a bar (its rim and halo included),
// but not of its clipped whitish ones (isWhiteCore): a white core carries no color.
float colorContrastOf(const cv::Mat& bgr, const cv::Rect& box, int lit_level) {
  const cv::Rect roi = box & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (lit_level > 255) return 0.f;  // no pixel is lit
  const uchar level = static_cast<uchar>(std::max(0, lit_level));
  ColorSums sums;
  addColorSums(bgr(roi), cv::Mat(), level, sums);
  return contrastOf(sums);
}

// A light's glow: the pixels around it whose max(B, G, R) is at least `low` (the local
// background's and glow_margin_dn) and below `high` (lit, or clipped).
struct GlowLevels {
  int low, high;
};

GlowLevels glowLevelsOf(const LightBarParams& params, int background_brightness, int lit) {
  return {background_brightness + params.glow_margin_dn, std::min(lit, int{kClippedDn})};
}

// The color contrast of the glow in a box grown by `grow` px each side.
float glowContrastOf(const cv::Mat& bgr, const cv::Rect& box, int grow, GlowLevels glow) {
  if (glow.low >= glow.high) return 0.f;  // no pixel is in the glow
  const cv::Rect roi = (box + cv::Size(2 * grow, 2 * grow) - cv::Point(grow, grow)) &
                       cv::Rect(0, 0, bgr.cols, bgr.rows);
  ColorSums sums;
  addGlowSums(bgr(roi), static_cast<uchar>(glow.low), static_cast<uchar>(glow.high), sums);
  return contrastOf(sums);
}

// The contrast a box's color is decided by: its lit pixels' when that reaches
// min_color_contrast; else, if the box holds a white core, its glow's (`grow` px around
// it), when that does; else none. A white core in a pink or bluish rim (the lens's color
// fringes are both) has the color of its glow, which only the light's own color reaches.
std::optional<float> decidedContrast(float lit_contrast, const cv::Mat& bgr, const cv::Rect& box,
                                     int grow, GlowLevels glow, const LightBarParams& params) {
  const auto passes = [&](float contrast) {
    return std::abs(contrast) >= params.min_color_contrast;
  };
  if (passes(lit_contrast)) return lit_contrast;
  if (!anyWhiteCore(bgr(box))) return std::nullopt;
  const float glow_contrast = glowContrastOf(bgr, box, grow, glow);
  if (passes(glow_contrast)) return glow_contrast;
  return std::nullopt;
}

// Bilinear sample of a CV_8U patch; points outside read as the nearest border pixel.
float sampleBilinear(const cv::Mat& grey, float x, float y) {
  if (x >= 0.f && y >= 0.f && x < static_cast<float>(grey.cols - 1) &&
      y < static_cast<float>(grey.rows - 1)) {
    // Inside (the common case): the same arithmetic without the clamps.
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const float fx = x - x0, fy = y - y0;
    const uchar* r0 = grey.data + y0 * grey.step[0] + x0;
    const uchar* r1 = r0 + grey.step[0];
    const float top = r0[0] + fx * (r0[1] - r0[0]);
    const float bottom = r1[0] + fx * (r1[1] - r1[0]);
    return top + fy * (bottom - top);
  }
  x = std::clamp(x, 0.f, static_cast<float>(grey.cols - 1));
  y = std::clamp(y, 0.f, static_cast<float>(grey.rows - 1));
  const int x0 = std::min(static_cast<int>(x), grey.cols - 2 < 0 ? 0 : grey.cols - 2);
  const int y0 = std::min(static_cast<int>(y), grey.rows - 2 < 0 ? 0 : grey.rows - 2);
  const int x1 = std::min(x0 + 1, grey.cols - 1), y1 = std::min(y0 + 1, grey.rows - 1);
  const float fx = x - x0, fy = y - y0;
  const uchar* r0 = grey.ptr<uchar>(y0);
  const uchar* r1 = grey.ptr<uchar>(y1);
  const float top = r0[x0] + fx * (r0[x1] - r0[x0]);
  const float bottom = r1[x0] + fx * (r1[x1] - r1[x0]);
  return top + fy * (bottom - top);
}

// The sum of the bilinear samples at on_axis + k n for k = -across .. across, added in that
// order: four samples at a time where all four lie inside, with the scalar arithmetic.
float sumAcross(const cv::Mat& grey, cv::Point2f on_axis, cv::Point2f n, int across) {
  float sum = 0.f;
  int k = -across;
#if CV_SIMD128
  const cv::v_float32x4 zero = cv::v_setzero_f32();
  const cv::v_float32x4 x_end = cv::v_setall_f32(static_cast<float>(grey.cols - 1));
  const cv::v_float32x4 y_end = cv::v_setall_f32(static_cast<float>(grey.rows - 1));
  const size_t step = grey.step[0];
  for (; k + 3 <= across; k += 4) {
    const cv::v_float32x4 kf(static_cast<float>(k), static_cast<float>(k + 1),
                             static_cast<float>(k + 2), static_cast<float>(k + 3));
    const cv::v_float32x4 x = cv::v_setall_f32(on_axis.x) + kf * cv::v_setall_f32(n.x);
    const cv::v_float32x4 y = cv::v_setall_f32(on_axis.y) + kf * cv::v_setall_f32(n.y);
    float xs[4], ys[4], samples[4];
    if (!cv::v_check_all((x >= zero) & (y >= zero) & (x < x_end) & (y < y_end))) {
      cv::v_store(xs, x);
      cv::v_store(ys, y);
      for (int j = 0; j < 4; ++j) sum += sampleBilinear(grey, xs[j], ys[j]);
      continue;
    }
    const cv::v_int32x4 x0 = cv::v_trunc(x), y0 = cv::v_trunc(y);
    int xi[4], yi[4];
    cv::v_store(xi, x0);
    cv::v_store(yi, y0);
    int c00[4], c01[4], c10[4], c11[4];  // converted to float four at a time, exactly
    for (int j = 0; j < 4; ++j) {
      const uchar* r0 = grey.data + static_cast<size_t>(yi[j]) * step + xi[j];
      c00[j] = r0[0], c01[j] = r0[1], c10[j] = r0[step], c11[j] = r0[step + 1];
    }
    const auto corner = [](const int* c) { return cv::v_cvt_f32(cv::v_load(c)); };
    const cv::v_float32x4 fx = x - cv::v_cvt_f32(x0), fy = y - cv::v_cvt_f32(y0);
    const cv::v_float32x4 top = corner(c00) + fx * (corner(c01) - corner(c00));
    const cv::v_float32x4 bottom = corner(c10) + fx * (corner(c11) - corner(c10));
    cv::v_store(samples, top + fy * (bottom - top));
    for (const float sample : samples) sum += sample;
  }
#endif
  for (; k <= across; ++k) {
    const cv::Point2f p = on_axis + static_cast<float>(k) * n;
    sum += sampleBilinear(grey, p.x, p.y);
  }
  return sum;
}

// Intensity ROI around a bar: the bar plus `margin` beyond its ends and `half_width` across,
// as max(B, G, R) (the whole lit envelope) and as the middle channel (what is bright in at
// least two channels: the saturated core of a bar, not its single-color glow).
struct BarPatch {
  cv::Mat max_ch;
  cv::Mat mid_ch;
  cv::Point2f origin;     // image position of the patch's pixel (0, 0)
  int brightest_max = 0;  // highest max(B, G, R) in the patch
  int brightest_mid = 0;  // highest middle channel in the patch
};

BarPatch intensityPatchAround(const cv::Mat& bgr, const CoarseBar& bar, float margin,
                              float half_width) {
  const cv::Point2f n = normalOf(bar.axis);
  const float half_len = 0.5f * bar.length_px + margin;
  std::vector<cv::Point2f> corners;
  for (float sa : {-1.f, 1.f})
    for (float sn : {-1.f, 1.f})
      corners.push_back(bar.center + sa * half_len * bar.axis + sn * (half_width + 1.f) * n);
  const cv::Rect roi = cv::boundingRect(corners) & cv::Rect(0, 0, bgr.cols, bgr.rows);
  BarPatch patch;
  patch.origin = cv::Point2f(static_cast<float>(roi.x), static_cast<float>(roi.y));
  if (roi.width < 2 || roi.height < 2) return patch;
  patch.mid_ch.create(roi.size(), CV_8UC1);
  patch.max_ch.create(roi.size(), CV_8UC1);
  const ChannelPeaks peaks = brightestAndMiddleChannels(bgr(roi), patch.max_ch, patch.mid_ch);
  patch.brightest_max = peaks.brightest;
  patch.brightest_mid = peaks.middle;
  return patch;
}

// Intensity-weighted centroid and principal axis of the bright half of the bar: a better
// axis than the blob outline for thin bars and saturated cores alike.
bool refineAxis(const cv::Mat& grey, cv::Point2f origin, CoarseBar& bar, float half_width) {
  const cv::Point2f n = normalOf(bar.axis);
  const cv::Point2f c = bar.center - origin;
  const float half_len = 0.5f * bar.length_px + 1.f;
  int lo = 255, hi = 0;
  for (int y = 0; y < grey.rows; ++y) {
    const uchar* row = grey.ptr<uchar>(y);
    for (int x = 0; x < grey.cols; ++x) {
      lo = std::min<int>(lo, row[x]);
      hi = std::max<int>(hi, row[x]);
    }
  }
  const float level = 0.5f * (lo + hi);
  double sw = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int y = 0; y < grey.rows; ++y) {
    const uchar* row = grey.ptr<uchar>(y);
    for (int x = 0; x < grey.cols; ++x) {
      const cv::Point2f d(x - c.x, y - c.y);
      if (std::abs(dot(d, n)) > half_width || std::abs(dot(d, bar.axis)) > half_len) continue;
      const double w = row[x] - level;
      if (w <= 0) continue;
      sw += w;
      sx += w * x;
      sy += w * y;
      sxx += w * x * x;
      syy += w * y * y;
      sxy += w * x * y;
    }
  }
  if (sw <= 0) return false;
  const double mx = sx / sw, my = sy / sw;
  const double cxx = sxx / sw - mx * mx, cyy = syy / sw - my * my, cxy = sxy / sw - mx * my;
  const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);  // major axis direction
  cv::Point2f axis(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)));
  if (axis.y < 0.f) axis = -axis;
  if (dot(axis, bar.axis) < 0.9f) return false;  // disagreement: keep the outline's axis
  bar.axis = axis;
  bar.center = cv::Point2f(static_cast<float>(mx), static_cast<float>(my)) + origin;
  return true;
}

// Sub-sample position of the steepest stretch of `slope` within [lo, hi]: the centroid of
// the contiguous run of samples above half the peak around the peak; -1 if no slope.
double steepestEdgeIndex(const std::vector<float>& slope, int lo, int hi, float min_slope) {
  int peak = lo;
  for (int i = lo; i <= hi; ++i)
    if (slope[i] > slope[peak]) peak = i;
  if (slope[peak] < min_slope) return -1.0;
  const float half = 0.5f * slope[peak];
  int a = peak, b = peak;
  while (a > lo && slope[a - 1] >= half) --a;
  while (b < hi && slope[b + 1] >= half) ++b;
  double sum = 0.0, weighted = 0.0;
  for (int i = a; i <= b; ++i) {
    sum += slope[i] - half;
    weighted += (slope[i] - half) * i;
  }
  return sum > 0.0 ? weighted / sum : peak;
}

// Sub-pixel ends from the longitudinal profile (grey summed across the bar): each end is
// where the profile is steepest. For a symmetric blur that is the true edge whatever the
// blur width and whatever the levels on either side (background, or a dimmer halo).
bool refineEnds(const cv::Mat& grey, cv::Point2f origin, const CoarseBar& bar, float margin,
                float half_width, cv::Point2f& top, cv::Point2f& bottom) {
  constexpr float kStep = 0.25f;
  const cv::Point2f n = normalOf(bar.axis);
  const cv::Point2f c = bar.center - origin;
  const float half_len = 0.5f * bar.length_px + margin;
  const int samples = static_cast<int>(std::ceil(2.f * half_len / kStep)) + 1;
  const int across = static_cast<int>(std::ceil(half_width));
  std::vector<float> profile(samples);
  for (int i = 0; i < samples; ++i) {
    profile[i] = sumAcross(grey, c + (-half_len + i * kStep) * bar.axis, n, across);
  }
  // Rising slope at the top end, falling slope (sign flipped) at the bottom end.
  std::vector<float> rise(samples, 0.f), fall(samples, 0.f);
  for (int i = 1; i + 1 < samples; ++i) {
    rise[i] = (profile[i + 1] - profile[i - 1]) / (2.f * kStep);
    fall[i] = -rise[i];
  }
  const int mid = samples / 2;
  const float min_slope = 3.f * (2 * across + 1);  // DN per pixel, summed across the strip
  const double i_top = steepestEdgeIndex(rise, 1, mid, min_slope);
  const double i_bottom = steepestEdgeIndex(fall, mid, samples - 2, min_slope);
  if (i_top < 0.0 || i_bottom < 0.0 || i_bottom - i_top < 1.0) return false;
  top = bar.center + static_cast<float>(-half_len + i_top * kStep) * bar.axis;
  bottom = bar.center + static_cast<float>(-half_len + i_bottom * kStep) * bar.axis;
  const float length = std::hypot(bottom.x - top.x, bottom.y - top.y);
  // The search window already bounds growth (a faint bar's blob is shorter than the bar);
  // a much shorter result means an edge was taken from noise inside the bar.
  return length > 0.5f * bar.length_px;
}

// Sub-pixel axis and ends. A saturated bar is a bright core inside a single-color glow
// (optical spread): its ends are the core's, measured on the middle channel. A bar bright
// in one channel only (unsaturated, low exposure) is measured on max(B, G, R).
void refineBar(const cv::Mat& bgr, const CoarseBar& coarse, const LightBarParams& params,
               LightBar& bar) {
  const float margin = std::max(4.f, 0.2f * coarse.length_px);
  const float half_width = std::ceil(0.5f * coarse.width_px) + 2.f;
  const BarPatch patch = intensityPatchAround(bgr, coarse, margin, half_width);
  if (patch.max_ch.empty()) return;
  const bool saturated_core =
      patch.brightest_mid >= params.saturated_core_ratio * patch.brightest_max;
  const cv::Mat& intensity = saturated_core ? patch.mid_ch : patch.max_ch;
  CoarseBar refined = coarse;
  if (!refineAxis(intensity, patch.origin, refined, half_width)) refined = coarse;
  cv::Point2f top, bottom;
  if (!refineEnds(intensity, patch.origin, refined, margin, half_width, top, bottom)) return;
  bar.top = top;
  bar.bottom = bottom;
}

// A bar unevenly bright along its length breaks into pieces end to end when its core is
// cut: two bars of one color and about one width (within 2x), parallel, on one line, that
// overlap by less than half the shorter or leave a gap shorter than it, are joined into one
// from the upper one's top to the lower one's bottom.
void joinBarsEndToEnd(std::vector<LightBar>& bars) {
  constexpr double kMaxAngleDeg = 10.0;
  for (bool joined = true; joined;) {
    joined = false;
    for (size_t i = 0; i < bars.size() && !joined; ++i)
      for (size_t j = i + 1; j < bars.size() && !joined; ++j) {
        const bool i_upper = bars[i].center.y <= bars[j].center.y;
        LightBar& a = i_upper ? bars[i] : bars[j];
        const LightBar& b = i_upper ? bars[j] : bars[i];
        if (a.color != b.color || std::abs(a.tilt_deg - b.tilt_deg) > kMaxAngleDeg) continue;
        const cv::Point2f axis = barAxis(a);
        const float shorter = std::min(a.length_px, b.length_px);
        const float gap = dot(b.top - a.bottom, axis);
        const float off_line = std::abs(dot(b.center - a.center, normalOf(axis)));
        const float wider = std::max(a.width_px, b.width_px);
        if (gap < -0.5f * shorter || gap > shorter || off_line > wider ||
            wider > 2.f * std::min(a.width_px, b.width_px) || dot(b.bottom - a.bottom, axis) <= 0.f)
          continue;
        a.bottom = b.bottom;
        a.center = 0.5f * (a.top + a.bottom);
        a.length_px = std::hypot(a.bottom.x - a.top.x, a.bottom.y - a.top.y);
        a.width_px = wider;
        a.peak_dn = std::max(a.peak_dn, b.peak_dn);
        a.tilt_deg = static_cast<float>(tiltDegOf(barAxis(a)));
        bars.erase(bars.begin() + static_cast<long>(i_upper ? j : i));
        joined = true;
      }
  }
}

// One physical bar can break into several blobs (JPEG ringing, uneven saturation): keep
// the longest of bars of one color whose centres lie next to each other.
void dropDuplicateBars(std::vector<LightBar>& bars) {
  std::sort(bars.begin(), bars.end(),
            [](const LightBar& a, const LightBar& b) { return a.length_px > b.length_px; });
  std::vector<LightBar> kept;
  for (const LightBar& bar : bars) {
    bool duplicate = false;
    for (const LightBar& k : kept) {
      if (k.color != bar.color) continue;
      const cv::Point2f axis = (k.bottom - k.top) / std::max(k.length_px, 1e-3f);
      const cv::Point2f d = bar.center - k.center;
      // Closer than 0.4 bar lengths across: no armor pairs bars that close (spacing >= 1 length).
      duplicate = std::abs(dot(d, axis)) <= 0.5f * k.length_px &&
                  std::abs(dot(d, normalOf(axis))) <=
                      0.5f * std::max(k.width_px, bar.width_px) + 0.4f * k.length_px;
      if (duplicate) break;
    }
    if (!duplicate) kept.push_back(bar);
  }
  bars.swap(kept);
}

// The middle channel (lit_pixels.hpp) of a BGR patch.
cv::Mat middleChannelOf(const cv::Mat& bgr_patch) {
  cv::Mat mid(bgr_patch.size(), CV_8UC1);
  for (int y = 0; y < bgr_patch.rows; ++y) {
    const uchar* p = bgr_patch.ptr<uchar>(y);
    uchar* m = mid.ptr<uchar>(y);
    for (int x = 0; x < bgr_patch.cols; ++x, p += 3) m[x] = middleChannel(p);
  }
  return mid;
}

// A blob: its outer outline and bounding box (image pixels), a box-sized mask (255 inside,
// holes filled) and its pixel count.
struct Region {
  std::vector<cv::Point> outline;
  cv::Rect box;
  cv::Mat mask;
  double area = 0.0;
};

// Pixel-count estimate of a blob from its pixel-centre outline (Pick's theorem):
// contourArea misses the half pixel outside the outline.
double blobAreaPx(const std::vector<cv::Point>& contour) {
  return cv::contourArea(contour) + 0.5 * cv::arcLength(contour, true) + 1.0;
}

// The regions of the blobs whose outer outlines findContours (RETR_EXTERNAL) finds, in its
// order (the last blob first; none in another's hole), moved by `offset`: those whose box may
// hold min_area pixels (a box under min_area - 1 pixels cannot), that `keep` keeps (asked
// before the costlier nesting test) and that do hold min_area pixels. Without masks when
// `with_masks` is false (a bar's core is judged by its outline and box alone).
template <class Keep>
std::vector<Region> regionsOf(const LitBlobs& blobs, double min_area, cv::Point offset,
                              const Keep& keep, bool with_masks) {
  std::vector<Region> regions;
  for (int b = blobs.count() - 1; b >= 0; --b) {
    const cv::Rect& box = blobs.box(b);
    if (box.area() + 1 < min_area || !keep(box) || blobs.isNested(b)) continue;
    const std::vector<cv::Point>& outline = blobs.outlineOf(b);
    if (outline.size() < 3) continue;
    Region r;
    r.area = blobAreaPx(outline);
    if (r.area < min_area) continue;
    r.box = box + offset;
    r.outline = outline;
    for (cv::Point& p : r.outline) p += offset;
    if (with_masks) r.mask = blobs.filledMaskOf(b);
    regions.push_back(std::move(r));
  }
  return regions;
}

// The highest value of a region; `values` covers the region's box.
int peakOf(const cv::Mat& values, const Region& region) { return maxInMask(values, region.mask); }

// The cores of a region: its pixels whose value is above background + level * (peak -
// background), the peak being the region's own; `values` covers the region's box. Cut at
// its own height, a blob loses its glow and the dimmer wall, floor or sticker it touches.
// `cores` labels them (its buffers reused from call to call).
std::vector<Region> coresOf(const cv::Mat& values, const Region& region, int peak, int background,
                            double level, double min_area, bool with_masks, LitBlobs& cores) {
  const int cut = background + static_cast<int>(level * std::max(0, peak - background));
  if (cut >= 255) return {};  // nothing is above
  // Above the cut (at least cut_dn) and inside the region's mask (0 or 255).
  const uchar cut_dn = static_cast<uchar>(std::max(0, cut + 1));
  cv::Mat above(region.box.size(), CV_8UC1);
  markAtLeastInMask(values, region.mask, cut_dn, above);
  cores.find(above, cv::Rect(0, 0, above.cols, above.rows));
  return regionsOf(
      cores, min_area, region.box.tl(), [](const cv::Rect&) { return true; }, with_masks);
}

bool hasBarShape(const Region& core, const LightBarParams& params, CoarseBar& coarse) {
  if (core.area < params.min_area_px) return false;
  coarse = coarseBarOf(core.outline);
  const double aspect = coarse.length_px / coarse.width_px;
  return coarse.length_px >= params.min_length_px && aspect >= params.min_aspect_ratio &&
         aspect <= params.max_aspect_ratio &&
         std::abs(tiltDegOf(coarse.axis)) <= params.max_tilt_deg;
}

// Color test of a bar-shaped core; fills `bar` (refined) when it passes. The color is
// summed over the core and a rim half its width around it, which carries the color when
// the core is white; else over its glow, one bar width around the core.
bool acceptBar(const cv::Mat& bgr, const Region& core, const CoarseBar& coarse, int color_level,
               GlowLevels glow, const LightBarParams& params, LightBar& bar) {
  const int rim = std::max(2, static_cast<int>(std::lround(0.5 * coarse.width_px)));
  const cv::Rect color_box = core.box + cv::Size(2 * rim, 2 * rim) - cv::Point(rim, rim);
  const int glow_px = std::max(2, static_cast<int>(std::lround(coarse.width_px)));
  const std::optional<float> contrast = decidedContrast(
      colorContrastOf(bgr, color_box, color_level), bgr, core.box, glow_px, glow, params);
  if (!contrast) return false;

  bar.width_px = coarse.width_px;
  bar.color = *contrast > 0.f ? Color::Blue : Color::Red;
  bar.color_contrast = *contrast;
  bar.top = coarse.center - 0.5f * coarse.length_px * coarse.axis;
  bar.bottom = coarse.center + 0.5f * coarse.length_px * coarse.axis;
  if (params.refine_subpixel) refineBar(bgr, coarse, params, bar);
  bar.center = 0.5f * (bar.top + bar.bottom);
  bar.length_px = std::hypot(bar.bottom.x - bar.top.x, bar.bottom.y - bar.top.y);
  bar.tilt_deg = static_cast<float>(tiltDegOf(barAxis(bar)));
  return true;
}

// The level a pixel's lit measure exceeds to be lit, over a local lit background.
int litLevel(const LightBarParams& params, int background) {
  return std::max(params.brightness_threshold, background + params.lit_margin_dn);
}

// The level a light's peak reaches at least: 1.5 margins above the local brightness
// (max(B, G, R), not the lit measure: a light outshines whatever surrounds it, grey or not),
// where the edges, glints and colored fringes of merely bright things (shelves, poles, a red
// pipe in a lit lab) stay below; in a dark frame, the lit threshold.
// At least 2: the lit map marks a lit pixel that is no seed with 1.
int seedLevel(const LightBarParams& params, int brightness) {
  return std::clamp(
      std::max(params.brightness_threshold, brightness + 3 * params.lit_margin_dn / 2), 2, 255);
}

// Zeroes `rect` of a CV_8U image (Mat::setTo's set-up costs more than a block's rows).
void clearRect(cv::Mat& image, const cv::Rect& rect) {
  for (int y = rect.y; y < rect.y + rect.height; ++y)
    std::memset(image.ptr<uchar>(y) + rect.x, 0, static_cast<size_t>(rect.width));
}

// The image pixels of block (bx, by).
cv::Rect blockRect(int bx, int by, cv::Size image) {
  return cv::Rect(bx * kBlockPx, by * kBlockPx, kBlockPx, kBlockPx) &
         cv::Rect(0, 0, image.width, image.height);
}

// The background map's value at an image point.
int backgroundAt(const cv::Mat& map, cv::Point p) {
  const int bx = std::clamp(p.x / kBlockPx, 0, map.cols - 1);
  const int by = std::clamp(p.y / kBlockPx, 0, map.rows - 1);
  return map.at<uchar>(by, bx);
}

// Pixel values over part of the frame: `image` holds the values of the frame's pixels from
// `origin` on.
struct Values {
  cv::Mat image;
  cv::Point origin;
  cv::Mat in(const cv::Rect& box) const { return image(box - origin); }
};

// Cuts a region in two steps, each piece at its own height: at core_level (bars glowing
// into each other, into a sticker or a lamp fall apart, each keeping its own peak), then
// each piece at core_tip_level: its core. `try_bar` tests a core and says whether it was
// bar-shaped. A piece with no bar-shaped core goes to `no_core` when given (to be cut on
// another measure), else it is tried whole (a dim bar, unevenly lit, keeps too little above
// core_tip_level).
template <class TryBar>
void cutIntoBars(const Values& values, const Region& region, int peak, int background,
                 const LightBarParams& params, const TryBar& try_bar, std::vector<Region>* no_core,
                 LitBlobs& cores) {
  const double min_area = params.min_area_px;
  for (const Region& piece : coresOf(values.in(region.box), region, peak, background,
                                     params.core_level, min_area, true, cores)) {
    const int piece_peak = peakOf(values.in(piece.box), piece);
    bool found = false;
    for (const Region& core : coresOf(values.in(piece.box), piece, piece_peak, background,
                                      params.core_tip_level, min_area, false, cores))
      found = try_bar(core) || found;
    if (found) continue;
    if (no_core)
      no_core->push_back(piece);
    else
      try_bar(piece);
  }
}

// A lit blob whose peak does not reach the seed level is the edge of something merely
// bright, never a light. Otherwise it is cut into bars on the core measure. A piece without a
// bar-shaped core whose brightest channel is clipped is a white core inside a saturated glow: it is
// cut again on the middle channel, and tried whole only when that finds no bar either.
void barsOfBlob(const cv::Mat& bgr, const cv::Mat& core_measure, const Region& blob,
                const LightBarParams& params, const LocalBackground& local, LitBlobs& cores,
                std::vector<LightBar>& bars) {
  const cv::Point middle = 0.5 * (blob.box.tl() + blob.box.br());
  const int peak = peakOf(core_measure(blob.box), blob);
  if (peak < seedLevel(params, backgroundAt(local.brightness, middle))) return;
  const int background = backgroundAt(local.lit, middle);
  const int mid_background = backgroundAt(local.middle, middle);
  const int lit = litLevel(params, background);
  const int color_level =
      background + static_cast<int>(params.color_pixel_fraction * (lit - background));
  const GlowLevels glow = glowLevelsOf(params, backgroundAt(local.brightness, middle), lit);
  const auto try_bar = [&](const Region& core) {
    CoarseBar coarse;
    LightBar bar;
    if (!hasBarShape(core, params, coarse)) return false;
    if (!acceptBar(bgr, core, coarse, color_level, glow, params, bar)) return true;
    bar.peak_dn = peak;
    bars.push_back(bar);
    return true;
  };
  std::vector<Region> no_core;
  const Values core_values{core_measure, {0, 0}};
  cutIntoBars(core_values, blob, peak, background, params, try_bar, &no_core, cores);
  for (const Region& piece : no_core) {
    bool found = false;
    if (peakOf(core_values.in(piece.box), piece) >= kClippedDn) {
      const auto try_mid = [&](const Region& core) {
        const bool shaped = try_bar(core);
        found = found || shaped;
        return shaped;
      };
      const Values mid{middleChannelOf(bgr(piece.box)), piece.box.tl()};
      cutIntoBars(mid, piece, peakOf(mid.in(piece.box), piece), mid_background, params, try_mid,
                  nullptr, cores);
    }
    if (!found) try_bar(piece);
  }
}

// Each pixel of a small CV_8U map becomes the least of its 3 x 3 neighbourhood (the map's
// edge repeated beyond it): cv::erode with its default kernel, without its set-up, which
// costs more than the map's few thousand pixels.
void erode3x3(cv::Mat& map) {
  cv::Mat across(map.size(), CV_8U);
  const int w = map.cols, h = map.rows;
  for (int y = 0; y < h; ++y) {
    const uchar* in = map.ptr<uchar>(y);
    uchar* out = across.ptr<uchar>(y);
    for (int x = 0; x < w; ++x)
      out[x] = std::min({in[std::max(0, x - 1)], in[x], in[std::min(w - 1, x + 1)]});
  }
  for (int y = 0; y < h; ++y) {
    const uchar* up = across.ptr<uchar>(std::max(0, y - 1));
    const uchar* row = across.ptr<uchar>(y);
    const uchar* down = across.ptr<uchar>(std::min(h - 1, y + 1));
    uchar* out = map.ptr<uchar>(y);
    for (int x = 0; x < w; ++x) out[x] = std::min({up[x], row[x], down[x]});
  }
}

}  // namespace

cv::Point2f barAxis(const LightBar& bar) {
  const cv::Point2f d = bar.bottom - bar.top;
  const float n = std::hypot(d.x, d.y);
  return n > 0.f ? d / n : cv::Point2f(0.f, 1.f);
}

LightBarFinder::LightBarFinder(LightBarParams params) : params_(params) {
  if (params_.brightness_threshold < 0 || params_.brightness_threshold > 254)
    throw std::invalid_argument("LightBarParams.brightness_threshold must be in [0, 254]");
  if (params_.lit_margin_dn < 0 || params_.lit_margin_dn > 254)
    throw std::invalid_argument("LightBarParams.lit_margin_dn must be in [0, 254]");
  if (!(params_.core_level >= 0.0 && params_.core_level < 1.0))
    throw std::invalid_argument("LightBarParams.core_level must be in [0, 1)");
  if (params_.min_aspect_ratio <= 0 || params_.max_aspect_ratio < params_.min_aspect_ratio)
    throw std::invalid_argument("LightBarParams: need 0 < min_aspect_ratio <= max_aspect_ratio");
}

// The local background of each measure: its mean per block, sampled on every 8th pixel of
// every 8th row (a bar cannot hide from a mean, but it raises it), then the darkest block
// of each 3 x 3 neighbourhood, so a block a bar fills still sees the background beside it.
void LightBarFinder::mapBackground(const cv::Mat& bgr) {
  constexpr int kStride = 8, kSamplesPerBlock = kBlockPx / kStride;
  const int bw = (bgr.cols + kBlockPx - 1) / kBlockPx, bh = (bgr.rows + kBlockPx - 1) / kBlockPx;
  cv::Mat* means[3] = {&background_.lit, &background_.middle, &background_.brightness};
  for (cv::Mat* mean : means) mean->create(bh, bw, CV_8U);  // the last frame's buffers
  // One row's samples of each measure, padded to whole blocks, and their sums down the
  // block's rows (at most 4 x 255).
  const size_t padded = static_cast<size_t>(bw) * kSamplesPerBlock;
  std::vector<uchar> measures(3 * padded, 0);
  std::vector<uint16_t> column_sums(3 * padded);
  for (int by = 0; by < bh; ++by) {
    std::fill(column_sums.begin(), column_sums.end(), uint16_t{0});
    const int y_end = std::min(bgr.rows, (by + 1) * kBlockPx);
    int rows = 0;
    for (int y = by * kBlockPx + kStride / 2; y < y_end; y += kStride, ++rows) {
      sampleRowMeasures(bgr.ptr<uchar>(y), bgr.cols, measures.data(), measures.data() + padded,
                        measures.data() + 2 * padded);
      for (size_t k = 0; k < 3 * padded; ++k) column_sums[k] += measures[k];  // vectorised
    }
    for (int bx = 0; bx < bw; ++bx) {
      // The samples of the block's row: kStride / 2 + k kStride from its left edge, inside.
      const int columns =
          (std::min(bgr.cols, (bx + 1) * kBlockPx) - bx * kBlockPx + kStride / 2 - 1) / kStride;
      const int n = std::max(1, rows * columns);
      for (int m = 0; m < 3; ++m) {
        const uint16_t* s =
            column_sums.data() + m * padded + kSamplesPerBlock * static_cast<size_t>(bx);
        means[m]->at<uchar>(by, bx) = static_cast<uchar>((s[0] + s[1] + s[2] + s[3]) / n);
      }
    }
  }
  for (cv::Mat* mean : means) erode3x3(*mean);
}

// Sets the lit map of a frame of `size` to 0. Only the blocks the last frame left lit are
// cleared: a dark frame's lit map stays almost all 0 and is not rewritten every frame.
void LightBarFinder::clearLitMap(cv::Size size) {
  const int bw = background_.lit.cols, bh = background_.lit.rows;
  if (binary_.size() != size || written_blocks_.size() != background_.lit.size()) {
    binary_.create(size, CV_8UC1);
    binary_.setTo(0);
  } else {
    for (int by = 0; by < bh; ++by)
      for (int b = 0; b < bw; ++b)
        if (written_blocks_.at<uchar>(by, b)) clearRect(binary_, blockRect(b, by, size));
  }
  written_blocks_.create(bh, bw, CV_8UC1);
  written_blocks_.setTo(0);
}

// Lit where the lit measure exceeds the block's threshold (the local background plus the
// margin, at least brightness_threshold), and only in blocks next to a seed (a pixel only a
// light can be: at the seed level, vivid), so that the edges and glints of bright things
// around the frame are not traced at all. Each block's largest byte (every other row) is
// found first, in one vectorised pass over the frame, and only blocks where it passes their
// threshold are done per pixel. Returns the bounding box of the lit blocks (empty if none).
cv::Rect LightBarFinder::binarise(const cv::Mat& bgr) {
  const int bw = background_.lit.cols, bh = background_.lit.rows;
  clearLitMap(bgr.size());
  // Every other row: a light spans at least min_length_px rows, tilted 40 degrees at most.
  blockMaxBytes32(bgr, block_max_);
  core_measure_.create(bgr.rows, bgr.cols, CV_8UC1);  // read only inside lit blobs
  cv::Mat has_lit(bh, bw, CV_8UC1, cv::Scalar(0)), has_seed(bh, bw, CV_8UC1, cv::Scalar(0));
  for (int by = 0; by < bh; ++by)
    for (int b = 0; b < bw; ++b) {
      const cv::Rect block = blockRect(b, by, bgr.size());
      const int background = background_.lit.at<uchar>(by, b);
      const int thr = std::min(254, litLevel(params_, background));
      if (block_max_.at<uchar>(by, b) <= thr) continue;
      has_lit.at<uchar>(by, b) = 1;
      const uchar seed_level =
          static_cast<uchar>(seedLevel(params_, background_.brightness.at<uchar>(by, b)));
      // binary_ and core_measure_ are alike: one byte a pixel, one frame wide.
      const bool seed = markLitPixels(bgr.ptr<uchar>(block.y) + 3 * block.x, bgr.step[0],
                                      block.width, block.height, static_cast<uchar>(thr),
                                      seed_level, binary_.ptr<uchar>(block.y) + block.x,
                                      core_measure_.ptr<uchar>(block.y) + block.x, binary_.step[0]);
      has_seed.at<uchar>(by, b) = seed;
    }
  cv::Mat near_seed;
  cv::dilate(has_seed, near_seed, cv::Mat());
  int bx_lo = bw, bx_hi = -1, by_lo = bh, by_hi = -1;
  for (int by = 0; by < bh; ++by)
    for (int b = 0; b < bw; ++b) {
      if (!has_lit.at<uchar>(by, b)) continue;
      if (!near_seed.at<uchar>(by, b)) {
        clearRect(binary_, blockRect(b, by, bgr.size()));
        continue;
      }
      written_blocks_.at<uchar>(by, b) = 1;
      bx_lo = std::min(bx_lo, b), bx_hi = std::max(bx_hi, b);
      by_lo = std::min(by_lo, by), by_hi = std::max(by_hi, by);
    }
  if (bx_hi < 0) return {};
  // One pixel of dark margin where the frame allows, so no blob touches the ROI border.
  const cv::Rect lit = blockRect(bx_lo, by_lo, bgr.size()) | blockRect(bx_hi, by_hi, bgr.size());
  return (lit + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect(0, 0, bgr.cols, bgr.rows);
}

std::vector<LightBar> LightBarFinder::find(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw std::invalid_argument("LightBarFinder::find needs a non-empty CV_8UC3 BGR image");
  mapBackground(bgr);
  const cv::Rect lit = binarise(bgr);
  std::vector<LightBar> bars;
  if (lit.empty()) return bars;
  // A blob with no seed in its box (lit_pixels.hpp) is the edge or glint of something
  // merely bright, never a light: it is not traced.
  // Nor is a blob whose lit pixels (or, around a white core, its glow: half its box's smaller
  // side around it, 2 to 4 px) are not on the whole red or blue (the colored fringes of
  // white things are both).
  const auto may_be_light = [&](const cv::Rect& box) {
    const cv::Point middle = 0.5 * (box.tl() + box.br());
    const int brightness = backgroundAt(background_.brightness, middle);
    const uchar level = static_cast<uchar>(seedLevel(params_, brightness));
    // The lit map holds each lit pixel's seed measure: one vectorised pass finds a seed.
    const cv::Mat lit_box = binary_(box);
    if (!anyAtLeast(lit_box, level)) return false;
    ColorSums sums;
    addColorSums(bgr(box), lit_box, 0, sums);
    const int grow = std::clamp(std::min(box.width, box.height) / 2, 2, 4);
    const int lit_level = litLevel(params_, backgroundAt(background_.lit, middle));
    const GlowLevels glow = glowLevelsOf(params_, brightness, lit_level);
    return decidedContrast(contrastOf(sums), bgr, box, grow, glow, params_).has_value();
  };
  blobs_.find(binary_, lit);
  for (const Region& blob : regionsOf(blobs_, params_.min_area_px, {0, 0}, may_be_light, true))
    barsOfBlob(bgr, core_measure_, blob, params_, background_, cores_, bars);
  joinBarsEndToEnd(bars);
  dropDuplicateBars(bars);
  return bars;
}

}  // namespace tracker
