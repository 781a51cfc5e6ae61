#include "sim/realism/plate_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "sim/realism/plate_pose.hpp"

namespace sim::realism {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Plate and sticker outlines (m, plate frame): the plate is 125 mm tall; the sticker's middle
// stays clear of the bars' glow.
constexpr double kPlateHalfHeight = 0.0625;
constexpr double kOutlineMargin = 0.02;
constexpr double kStickerHalfWidth = 0.035;
constexpr double kStickerHalfHeight = 0.045;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

cv::Mat maxChannel(const cv::Mat& bgr) {
  std::vector<cv::Mat> ch;
  cv::split(bgr, ch);
  cv::Mat v;
  cv::max(ch[0], ch[1], v);
  cv::max(v, ch[2], v);
  return v;
}

// Plate-plane (m) to image homography from the four tips.
cv::Matx33d plateHomography(const std::array<cv::Point2f, 4>& corners, tracker::ArmorType type) {
  const std::array<cv::Point3d, 4> tips = plateTips(type);
  std::vector<cv::Point2f> src, dst(corners.begin(), corners.end());
  for (const cv::Point3d& p : tips)
    src.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  return cv::Matx33d(cv::getPerspectiveTransform(src, dst));
}

std::vector<cv::Point> projectedRect(const cv::Matx33d& H, double hx, double hy) {
  std::vector<cv::Point> out;
  for (const cv::Point2d p :
       {cv::Point2d(-hx, -hy), cv::Point2d(-hx, hy), cv::Point2d(hx, hy), cv::Point2d(hx, -hy)}) {
    const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1);
    out.emplace_back(static_cast<int>(std::lround(q[0] / q[2])),
                     static_cast<int>(std::lround(q[1] / q[2])));
  }
  return out;
}

cv::Mat polygonMask(cv::Size size, const std::vector<cv::Point>& polygon) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8U);
  cv::fillConvexPoly(mask, polygon, cv::Scalar(255));
  return mask;
}

std::vector<double> greyValues(const cv::Mat& bgr, const cv::Mat& mask) {
  std::vector<double> out;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x)
      if (mask.at<uchar>(y, x)) {
        const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
        out.push_back((p[0] + p[1] + p[2]) / 3.0);
      }
  return out;
}

double ownShare(const cv::Scalar& mean_bgr, tracker::Color color) {
  const double sum = mean_bgr[0] + mean_bgr[1] + mean_bgr[2];
  if (!(sum > 0)) return kNaN;
  return (color == tracker::Color::Red ? mean_bgr[2] : mean_bgr[0]) / sum;
}

double bilinear(const cv::Mat& v, cv::Point2d p) {
  const int x0 = static_cast<int>(std::floor(p.x)), y0 = static_cast<int>(std::floor(p.y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= v.cols || y0 + 1 >= v.rows) return kNaN;
  const double fx = p.x - x0, fy = p.y - y0;
  const auto at = [&](int x, int y) { return static_cast<double>(v.at<uchar>(y, x)); };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

struct BarStats {
  double lit_aspect = kNaN, saturated = kNaN, halo_fwhm = kNaN, core_own = kNaN, rim_own = kNaN,
         bar_mean_dn = kNaN;
};

// The profile of V across the bar through its middle half, 0.25 px steps out to `reach`.
std::vector<double> crossProfile(const cv::Mat& v, cv::Point2d top, cv::Point2d bottom,
                                 double reach, double step) {
  const cv::Point2d axis = bottom - top;
  const double len = std::hypot(axis.x, axis.y);
  const cv::Point2d d = axis / len, n(-d.y, d.x);
  const cv::Point2d mid = (top + bottom) / 2.0;
  std::vector<double> profile;
  for (double s = -reach; s <= reach + 1e-9; s += step) {
    double sum = 0;
    int count = 0;
    for (int k = -4; k <= 4; ++k) {
      const double x = bilinear(v, mid + n * s + d * (len / 4.0 * k / 4.0));
      if (std::isfinite(x)) {
        sum += x;
        ++count;
      }
    }
    profile.push_back(count ? sum / count : kNaN);
  }
  return profile;
}

BarStats measureBar(const cv::Mat& bgr, const cv::Mat& v, cv::Point2d top, cv::Point2d bottom,
                    double spacing_px, double background, const StatsInput& in) {
  BarStats b;
  const double len = cv::norm(bottom - top);
  const cv::Point2f mid((top + bottom) / 2.0);
  const std::vector<cv::Point> region =
      litRegion(v, in.threshold, mid, static_cast<float>(std::max(2.0, len / 4)));
  const double step = 0.25;
  b.halo_fwhm = fwhm(crossProfile(v, top, bottom, 0.4 * spacing_px, step), step, background) / len;
  if (region.empty()) return b;
  // minAreaRect spans pixel centres: a pixel more on each side is the region's extent.
  const cv::RotatedRect rect = cv::minAreaRect(region);
  const double lo = std::min(rect.size.width, rect.size.height) + 1.0;
  const double hi = std::max(rect.size.width, rect.size.height) + 1.0;
  b.lit_aspect = hi / lo;
  cv::Mat lit = cv::Mat::zeros(v.size(), CV_8U);
  std::vector<double> values;
  int saturated = 0;
  for (const cv::Point& p : region) {
    lit.at<uchar>(p) = 255;
    values.push_back(v.at<uchar>(p));
    saturated += v.at<uchar>(p) >= kSaturatedDn;
  }
  b.saturated = static_cast<double>(saturated) / region.size();
  double sum = 0;
  for (double x : values) sum += x;
  b.bar_mean_dn = sum / values.size();
  const double core_level = percentile(values, 0.9);
  cv::Mat core = cv::Mat::zeros(v.size(), CV_8U);
  for (const cv::Point& p : region)
    if (v.at<uchar>(p) >= core_level) core.at<uchar>(p) = 255;
  b.core_own = ownShare(cv::mean(bgr, core), in.color);
  cv::Mat ring;
  cv::dilate(lit, ring, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  ring.setTo(0, lit);
  b.rim_own = ownShare(cv::mean(bgr, ring), in.color);
  return b;
}

double meanOfFinite(double a, double b) {
  if (std::isfinite(a) && std::isfinite(b)) return (a + b) / 2;
  return std::isfinite(a) ? a : b;
}

}  // namespace

const std::vector<std::string>& statNames() {
  static const std::vector<std::string> names{"lit_aspect",    "saturated",       "halo_fwhm",
                                              "core_own",      "rim_own",         "bar_mean_dn",
                                              "background_dn", "sticker_contrast"};
  return names;
}

std::vector<double> values(const PlateStats& s) {
  return {s.lit_aspect, s.saturated,   s.halo_fwhm,     s.core_own,
          s.rim_own,    s.bar_mean_dn, s.background_dn, s.sticker_contrast};
}

cv::Rect plateWindow(const std::array<cv::Point2f, 4>& c, cv::Size image_size) {
  const cv::Point2f left = (c[0] + c[1]) / 2, right = (c[2] + c[3]) / 2;
  const double spacing = cv::norm(right - left);
  const cv::Point2f centre = (left + right) / 2;
  const int half = static_cast<int>(std::ceil(std::max(spacing, 8.0)));
  const cv::Rect window(static_cast<int>(std::lround(centre.x)) - half,
                        static_cast<int>(std::lround(centre.y)) - half, 2 * half, 2 * half);
  return window & cv::Rect({0, 0}, image_size);
}

std::vector<cv::Point> litRegion(const cv::Mat& value, int threshold, cv::Point2f mid,
                                 float reach) {
  cv::Mat lit = value > threshold, labels;
  const int n = cv::connectedComponents(lit, labels, 8, CV_32S);
  if (n <= 1) return {};
  int best = 0;
  double best_d = reach;
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l == 0) continue;
      const double d = std::hypot(x - mid.x, y - mid.y);
      if (d <= best_d) {
        best_d = d;
        best = l;
      }
    }
  std::vector<cv::Point> out;
  if (best == 0) return out;
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
      if (labels.at<int>(y, x) == best) out.emplace_back(x, y);
  return out;
}

double fwhm(const std::vector<double>& profile, double step_px, double background) {
  size_t peak = 0;
  for (size_t i = 0; i < profile.size(); ++i)
    if (std::isfinite(profile[i]) && (!std::isfinite(profile[peak]) || profile[i] > profile[peak]))
      peak = i;
  if (!std::isfinite(profile[peak]) || !(profile[peak] > background)) return kNaN;
  const double half = background + (profile[peak] - background) / 2;
  // Walks out from the peak to the first sample at or below half, interpolating linearly.
  const auto edge = [&](int dir) {
    for (int i = static_cast<int>(peak); i + dir >= 0 && i + dir < static_cast<int>(profile.size());
         i += dir) {
      const double a = profile[static_cast<size_t>(i)], b = profile[static_cast<size_t>(i + dir)];
      if (!std::isfinite(b)) return kNaN;
      if (b <= half) return (i + dir * (a - half) / (a - b)) * step_px;
    }
    return kNaN;  // never falls to half inside the profile
  };
  const double right = edge(+1), left = edge(-1);
  return right - left;
}

PlateStats measurePlate(const cv::Mat& bgr_full, const StatsInput& in) {
  PlateStats s{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
  const cv::Rect window = plateWindow(in.corners, bgr_full.size());
  if (window.area() == 0) return s;
  const cv::Mat bgr = bgr_full(window);
  const cv::Mat v = maxChannel(bgr);
  std::array<cv::Point2d, 4> c;
  for (size_t i = 0; i < 4; ++i)
    c[i] = cv::Point2d(in.corners[i]) - cv::Point2d(window.x, window.y);
  std::array<cv::Point2f, 4> cf;
  for (size_t i = 0; i < 4; ++i) cf[i] = cv::Point2f(c[i]);
  const cv::Matx33d H = plateHomography(cf, in.type);
  const tracker::ArmorGeometry& g = tracker::geometryOf(in.type);

  cv::Mat outside = polygonMask(bgr.size(), projectedRect(H, g.bar_spacing_m / 2 + kOutlineMargin,
                                                          kPlateHalfHeight + kOutlineMargin));
  cv::bitwise_not(outside, outside);
  s.background_dn = percentile(greyValues(bgr, outside), 0.5);

  const std::vector<double> sticker = greyValues(
      bgr, polygonMask(bgr.size(), projectedRect(H, kStickerHalfWidth, kStickerHalfHeight)));
  const double p5 = percentile(sticker, 0.05), p95 = percentile(sticker, 0.95);
  if (p95 + p5 > 0) s.sticker_contrast = (p95 - p5) / (p95 + p5);

  const double spacing = cv::norm((c[2] + c[3]) / 2.0 - (c[0] + c[1]) / 2.0);
  const double bg_v = percentile(
      [&] {
        std::vector<double> out;
        for (int y = 0; y < v.rows; ++y)
          for (int x = 0; x < v.cols; ++x)
            if (outside.at<uchar>(y, x)) out.push_back(v.at<uchar>(y, x));
        return out;
      }(),
      0.5);
  const BarStats left = measureBar(bgr, v, c[0], c[1], spacing, bg_v, in);
  const BarStats right = measureBar(bgr, v, c[3], c[2], spacing, bg_v, in);
  s.lit_aspect = meanOfFinite(left.lit_aspect, right.lit_aspect);
  s.saturated = meanOfFinite(left.saturated, right.saturated);
  s.halo_fwhm = meanOfFinite(left.halo_fwhm, right.halo_fwhm);
  s.core_own = meanOfFinite(left.core_own, right.core_own);
  s.rim_own = meanOfFinite(left.rim_own, right.rim_own);
  s.bar_mean_dn = meanOfFinite(left.bar_mean_dn, right.bar_mean_dn);
  return s;
}

}  // namespace sim::realism
