#include "tracker/perception/light_bar.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "tracker/core/angles.hpp"

namespace tracker {
namespace {

// A bar before sub-pixel refinement: centre, unit axis (pointing down), extents.
struct CoarseBar {
  cv::Point2f center;
  cv::Point2f axis;
  float length_px;
  float width_px;
};

float dot(cv::Point2f a, cv::Point2f b) { return a.x * b.x + a.y * b.y; }
cv::Point2f normalOf(cv::Point2f axis) { return {-axis.y, axis.x}; }

// Pixel-count estimate of a blob from its pixel-centre outline (Pick's theorem):
// contourArea misses the half pixel outside the outline.
double blobAreaPx(const std::vector<cv::Point>& contour) {
  return cv::contourArea(contour) + 0.5 * cv::arcLength(contour, true) + 1.0;
}

CoarseBar coarseBarOf(const std::vector<cv::Point>& contour) {
  const cv::RotatedRect rr = cv::minAreaRect(contour);
  cv::Point2f corners[4];
  rr.points(corners);
  const cv::Point2f e01 = corners[1] - corners[0];
  const cv::Point2f e12 = corners[2] - corners[1];
  const float n01 = std::hypot(e01.x, e01.y), n12 = std::hypot(e12.x, e12.y);
  cv::Point2f axis = n01 >= n12 ? e01 : e12;
  const float norm = std::max(n01, n12);
  axis = norm > 0.f ? axis / norm : cv::Point2f(0.f, 1.f);
  if (axis.y < 0.f) axis = -axis;
  // The outline runs through pixel centres: the blob is one pixel larger each way.
  return {rr.center, axis, std::max(n01, n12) + 1.f, std::min(n01, n12) + 1.f};
}

double tiltDegOf(cv::Point2f axis_down) {
  return std::atan2(-axis_down.x, axis_down.y) * kRadToDeg;
}

// Sums R and B over the lit pixels (halo included) of the blob's neighbourhood.
float colorContrastOf(const cv::Mat& bgr, const cv::Rect& blob_box, int lit_level) {
  const cv::Rect roi =
      (blob_box + cv::Size(4, 4) - cv::Point(2, 2)) & cv::Rect(0, 0, bgr.cols, bgr.rows);
  double sum_b = 0.0, sum_r = 0.0;
  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    const uchar* p = bgr.ptr<uchar>(y) + 3 * roi.x;
    for (int x = 0; x < roi.width; ++x, p += 3) {
      if (std::max({p[0], p[1], p[2]}) < lit_level) continue;
      sum_b += p[0];
      sum_r += p[2];
    }
  }
  const double total = sum_b + sum_r;
  return total > 0.0 ? static_cast<float>((sum_b - sum_r) / total) : 0.f;
}

// Bilinear sample of a CV_8U patch; points outside read as the nearest border pixel.
float sampleBilinear(const cv::Mat& grey, float x, float y) {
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
  for (int y = 0; y < roi.height; ++y) {
    const uchar* p = bgr.ptr<uchar>(roi.y + y) + 3 * roi.x;
    uchar* mid = patch.mid_ch.ptr<uchar>(y);
    uchar* hi = patch.max_ch.ptr<uchar>(y);
    for (int x = 0; x < roi.width; ++x, p += 3) {
      const uchar lo = std::min({p[0], p[1], p[2]});
      hi[x] = std::max({p[0], p[1], p[2]});
      mid[x] = static_cast<uchar>(p[0] + p[1] + p[2] - lo - hi[x]);
      patch.brightest_mid = std::max<int>(patch.brightest_mid, mid[x]);
      patch.brightest_max = std::max<int>(patch.brightest_max, hi[x]);
    }
  }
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
    const cv::Point2f on_axis = c + (-half_len + i * kStep) * bar.axis;
    float sum = 0.f;
    for (int k = -across; k <= across; ++k) {
      const cv::Point2f p = on_axis + static_cast<float>(k) * n;
      sum += sampleBilinear(grey, p.x, p.y);
    }
    profile[i] = sum;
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

// One physical bar can break into several blobs (JPEG ringing, uneven saturation): keep
// the longest of bars whose centres lie next to each other.
void dropDuplicateBars(std::vector<LightBar>& bars) {
  std::sort(bars.begin(), bars.end(),
            [](const LightBar& a, const LightBar& b) { return a.length_px > b.length_px; });
  std::vector<LightBar> kept;
  for (const LightBar& bar : bars) {
    bool duplicate = false;
    for (const LightBar& k : kept) {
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

}  // namespace

cv::Point2f barAxis(const LightBar& bar) {
  const cv::Point2f d = bar.bottom - bar.top;
  const float n = std::hypot(d.x, d.y);
  return n > 0.f ? d / n : cv::Point2f(0.f, 1.f);
}

LightBarFinder::LightBarFinder(LightBarParams params) : params_(params) {
  if (params_.brightness_threshold < 0 || params_.brightness_threshold > 254)
    throw std::invalid_argument("LightBarParams.brightness_threshold must be in [0, 254]");
  if (params_.min_aspect_ratio <= 0 || params_.max_aspect_ratio < params_.min_aspect_ratio)
    throw std::invalid_argument("LightBarParams: need 0 < min_aspect_ratio <= max_aspect_ratio");
}

// Lit where max(B, G, R) > threshold; color-agnostic, so saturated red and blue both pass.
// A low-exposure frame is almost all dark, so each row is scanned in blocks: a block's
// bytes are max-reduced first (vectorises well) and only lit blocks are done per pixel.
// Returns the bounding box of the lit blocks (empty if none) so contours are traced there.
cv::Rect LightBarFinder::binarise(const cv::Mat& bgr) {
  constexpr int kBlockPx = 32;
  binary_.create(bgr.rows, bgr.cols, CV_8UC1);
  const uchar thr = static_cast<uchar>(params_.brightness_threshold);
  int x_lo = bgr.cols, x_hi = -1, y_lo = bgr.rows, y_hi = -1;
  for (int y = 0; y < bgr.rows; ++y) {
    const uchar* src = bgr.ptr<uchar>(y);
    uchar* dst = binary_.ptr<uchar>(y);
    for (int bx = 0; bx < bgr.cols; bx += kBlockPx) {
      const int n = std::min(kBlockPx, bgr.cols - bx);
      const uchar* block = src + 3 * bx;
      uchar brightest = 0;
      for (int i = 0; i < 3 * n; ++i) brightest = std::max(brightest, block[i]);
      if (brightest <= thr) {
        std::memset(dst + bx, 0, n);
        continue;
      }
      for (int x = bx; x < bx + n; ++x) {
        const uchar m = std::max(std::max(src[3 * x], src[3 * x + 1]), src[3 * x + 2]);
        dst[x] = m > thr ? 255 : 0;
      }
      x_lo = std::min(x_lo, bx);
      x_hi = std::max(x_hi, bx + n);
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y + 1);
    }
  }
  if (x_hi < 0) return {};
  // One pixel of dark margin where the frame allows, so no blob touches the ROI border.
  const cv::Rect lit(x_lo - 1, y_lo - 1, x_hi - x_lo + 2, y_hi - y_lo + 2);
  return lit & cv::Rect(0, 0, bgr.cols, bgr.rows);
}

std::vector<LightBar> LightBarFinder::find(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw std::invalid_argument("LightBarFinder::find needs a non-empty CV_8UC3 BGR image");
  const cv::Rect lit = binarise(bgr);
  contours_.clear();
  if (!lit.empty())
    cv::findContours(binary_(lit), contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, lit.tl());

  std::vector<LightBar> bars;
  const int lit_level =
      static_cast<int>(params_.color_pixel_fraction * params_.brightness_threshold);
  for (const auto& contour : contours_) {
    if (contour.size() < 3 || blobAreaPx(contour) < params_.min_area_px) continue;
    CoarseBar coarse = coarseBarOf(contour);
    const double aspect = coarse.length_px / coarse.width_px;
    if (coarse.length_px < params_.min_length_px || aspect < params_.min_aspect_ratio ||
        aspect > params_.max_aspect_ratio ||
        std::abs(tiltDegOf(coarse.axis)) > params_.max_tilt_deg)
      continue;
    const float contrast = colorContrastOf(bgr, cv::boundingRect(contour), lit_level);
    if (std::abs(contrast) < params_.min_color_contrast) continue;

    LightBar bar;
    bar.width_px = coarse.width_px;
    bar.color = contrast > 0.f ? Color::Blue : Color::Red;
    bar.color_contrast = contrast;
    bar.top = coarse.center - 0.5f * coarse.length_px * coarse.axis;
    bar.bottom = coarse.center + 0.5f * coarse.length_px * coarse.axis;
    if (params_.refine_subpixel) refineBar(bgr, coarse, params_, bar);
    bar.center = 0.5f * (bar.top + bar.bottom);
    bar.length_px = std::hypot(bar.bottom.x - bar.top.x, bar.bottom.y - bar.top.y);
    bar.tilt_deg = static_cast<float>(tiltDegOf(barAxis(bar)));
    bars.push_back(bar);
  }
  dropDuplicateBars(bars);
  return bars;
}

}  // namespace tracker
