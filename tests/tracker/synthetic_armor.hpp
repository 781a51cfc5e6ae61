// Header-only test helper: draws armors (and distractor lights) with OpenCV from known 3D
// poses projected with a known camera, so detector and PnP tests have exact ground truth.
//
// Bars are drawn like a saturated real light bar: a nearly white core (the physical bar)
// inside a colored halo. Edges are anti-aliased exactly by drawing each object's ROI at
// `kSupersample` x resolution and box-averaging it down. Ground-truth keypoints are the
// projected ends of the bar centrelines, in ArmorDetection's order (TL, BL, BR, TR).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "tracker/core/angles.hpp"
#include "tracker/core/types.hpp"
#include "tracker/perception/pnp_solver.hpp"

namespace synthetic {

using tracker::ArmorType;
using tracker::CameraCalibration;
using tracker::Color;

constexpr int kSupersample = 8;
using tracker::kDegToRad;
using tracker::kPi;

// 1280x1024, fx = fy = 1400 px (fovy ~ 40 deg), principal point at the image centre.
inline CameraCalibration testCamera() {
  CameraCalibration c;
  c.width = 1280;
  c.height = 1024;
  c.K = cv::Matx33d(1400, 0, 639.5, 0, 1400, 511.5, 0, 0, 1);
  return c;
}

// Armor-frame -> camera rotation: yaw about the camera's vertical (y) axis, then the plate's
// own pitch with its top leaning away from the camera by pitch_back (RoboMaster: 15 deg).
inline Eigen::Matrix3d armorRotation(double yaw_rad, double pitch_back_rad = 0.0) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(-pitch_back_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

struct ArmorSpec {
  ArmorType type = ArmorType::Small;
  Color color = Color::Blue;
  Eigen::Vector3d position_c{0.0, 0.0, 3.0};
  Eigen::Matrix3d R_c_armor = Eigen::Matrix3d::Identity();
};

struct BarStyle {
  double bar_width_m = 0.010;  // physical width of the light strip
  double halo_m = 0.003;       // glow around it
  double core_level = 245;     // DN of the core's color channel; the others ~92% of it
  double halo_level = 200;     // DN of the halo's color channel
  // false: an unsaturated low-exposure bar, the core in the bar's color only (no white).
  bool white_core = true;
};

inline cv::Scalar coreColor(Color c, const BarStyle& s) {
  const double hi = s.core_level, lo = (s.white_core ? 0.92 : 0.12) * s.core_level;
  return c == Color::Blue ? cv::Scalar(hi, lo, lo) : cv::Scalar(lo, lo, hi);
}
inline cv::Scalar haloColor(Color c, const BarStyle& s) {
  const double hi = s.halo_level, lo = 0.15 * s.halo_level;
  return c == Color::Blue ? cv::Scalar(hi, 2 * lo, lo) : cv::Scalar(lo, lo, hi);
}

inline cv::Point2d project(const CameraCalibration& cam, const Eigen::Vector3d& p_c) {
  std::vector<cv::Point3d> in{cv::Point3d(p_c.x(), p_c.y(), p_c.z())};
  std::vector<cv::Point2d> out;
  cv::Mat dist(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) dist.at<double>(i) = cam.dist[i];
  cv::projectPoints(in, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(cam.K), dist, out);
  return out[0];
}

struct Polygon {
  std::vector<cv::Point2d> points;  // image pixels, convex
  cv::Scalar bgr;
};

// Sets every pixel whose centre lies inside the convex polygon (either winding). Unlike
// cv::fillConvexPoly, which also paints the right and bottom boundary pixels, this has
// no bias, so the supersampled coverage is exact to 1/S^2.
inline void fillConvexByCentres(cv::Mat& img, const std::vector<cv::Point2d>& poly,
                                const cv::Scalar& bgr) {
  double x_lo = 1e18, x_hi = -1e18, y_lo = 1e18, y_hi = -1e18;
  for (const auto& p : poly) {
    x_lo = std::min(x_lo, p.x);
    x_hi = std::max(x_hi, p.x);
    y_lo = std::min(y_lo, p.y);
    y_hi = std::max(y_hi, p.y);
  }
  const int n = static_cast<int>(poly.size());
  double area2 = 0;
  for (int i = 0; i < n; ++i)
    area2 += poly[i].x * poly[(i + 1) % n].y - poly[(i + 1) % n].x * poly[i].y;
  const double orient = area2 >= 0 ? 1.0 : -1.0;
  const cv::Vec3b value(cv::saturate_cast<uchar>(bgr[0]), cv::saturate_cast<uchar>(bgr[1]),
                        cv::saturate_cast<uchar>(bgr[2]));
  const int y0 = std::max(0, static_cast<int>(std::ceil(y_lo))),
            y1 = std::min(img.rows - 1, static_cast<int>(std::floor(y_hi)));
  const int x0 = std::max(0, static_cast<int>(std::ceil(x_lo))),
            x1 = std::min(img.cols - 1, static_cast<int>(std::floor(x_hi)));
  for (int y = y0; y <= y1; ++y) {
    cv::Vec3b* row = img.ptr<cv::Vec3b>(y);
    for (int x = x0; x <= x1; ++x) {
      bool inside = true;
      for (int i = 0; i < n && inside; ++i) {
        const cv::Point2d& a = poly[i];
        const cv::Point2d& b = poly[(i + 1) % n];
        inside = orient * ((b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x)) > 0;
      }
      if (inside) row[x] = value;
    }
  }
}

// Fills convex polygons in order, exactly anti-aliased: the covering ROI is drawn at
// kSupersample x (pixel centres: X = (x + 0.5) S - 0.5) and box-averaged back.
inline void fillSupersampled(cv::Mat& img, const std::vector<Polygon>& polygons) {
  std::vector<cv::Point2f> all;
  for (const auto& poly : polygons)
    for (const auto& p : poly.points)
      all.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  if (all.empty()) return;
  cv::Rect roi = cv::boundingRect(all);
  roi = cv::Rect(roi.x - 2, roi.y - 2, roi.width + 4, roi.height + 4) &
        cv::Rect(0, 0, img.cols, img.rows);
  if (roi.empty()) return;
  const int S = kSupersample;
  cv::Mat hi;
  cv::resize(img(roi), hi, cv::Size(roi.width * S, roi.height * S), 0, 0, cv::INTER_NEAREST);
  for (const auto& poly : polygons) {
    std::vector<cv::Point2d> scaled;
    for (const auto& p : poly.points)
      scaled.emplace_back(((p.x - roi.x) + 0.5) * S - 0.5, ((p.y - roi.y) + 0.5) * S - 0.5);
    fillConvexByCentres(hi, scaled, poly.bgr);
  }
  cv::Mat lo;
  cv::resize(hi, lo, roi.size(), 0, 0, cv::INTER_AREA);
  lo.copyTo(img(roi));
}

// Projected outline of a flat rectangle in the armor plane (armor frame, z = 0).
inline std::vector<cv::Point2d> projectRect(const CameraCalibration& cam, const ArmorSpec& a,
                                            double cx, double cy, double half_w, double half_h) {
  std::vector<cv::Point2d> out;
  for (const auto& d : {Eigen::Vector2d(-1, -1), Eigen::Vector2d(-1, 1), Eigen::Vector2d(1, 1),
                        Eigen::Vector2d(1, -1)}) {
    const Eigen::Vector3d p_a(cx + d.x() * half_w, cy + d.y() * half_h, 0.0);
    out.push_back(project(cam, a.R_c_armor * p_a + a.position_c));
  }
  return out;
}

// Ground-truth keypoints of an armor: projected bar-centreline ends.
inline std::array<cv::Point2f, 4> groundTruthKeypoints(const CameraCalibration& cam,
                                                       const ArmorSpec& a) {
  std::array<cv::Point2f, 4> k;
  const auto model = tracker::armorModelPoints(a.type);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p_a(model[i].x, model[i].y, model[i].z);
    const cv::Point2d p = project(cam, a.R_c_armor * p_a + a.position_c);
    k[i] = cv::Point2f(static_cast<float>(p.x), static_cast<float>(p.y));
  }
  return k;
}

// Draws both light bars of an armor; returns its ground-truth keypoints.
inline std::array<cv::Point2f, 4> drawArmor(cv::Mat& img, const CameraCalibration& cam,
                                            const ArmorSpec& a, const BarStyle& style = {}) {
  const auto& g = tracker::geometryOf(a.type);
  std::vector<Polygon> polys;
  for (double side : {-1.0, 1.0}) {
    const double x = side * 0.5 * g.bar_spacing_m;
    const double hw = 0.5 * style.bar_width_m, hl = 0.5 * g.bar_length_m;
    polys.push_back({projectRect(cam, a, x, 0.0, hw + style.halo_m, hl + style.halo_m),
                     haloColor(a.color, style)});
    polys.push_back({projectRect(cam, a, x, 0.0, hw, hl), coreColor(a.color, style)});
  }
  fillSupersampled(img, polys);
  return groundTruthKeypoints(cam, a);
}

// A lone bar drawn straight in the image (distractor), from its two end points.
inline void drawBar2d(cv::Mat& img, cv::Point2d top, cv::Point2d bottom, double width_px,
                      Color color, const BarStyle& style = {}) {
  const cv::Point2d d = bottom - top;
  const cv::Point2d axis = d / std::hypot(d.x, d.y);
  const cv::Point2d n(-axis.y, axis.x);
  auto quad = [&](double grow) {
    const double hw = 0.5 * width_px + grow;
    return std::vector<cv::Point2d>{top - grow * axis - hw * n, bottom + grow * axis - hw * n,
                                    bottom + grow * axis + hw * n, top - grow * axis + hw * n};
  };
  fillSupersampled(img,
                   {{quad(2.0), haloColor(color, style)}, {quad(0.0), coreColor(color, style)}});
}

// A round lamp (distractor): colored disc with a white centre.
inline void drawLamp(cv::Mat& img, cv::Point2d center, double radius_px, Color color,
                     const BarStyle& style = {}) {
  auto disc = [&](double r) {
    std::vector<cv::Point2d> pts;
    for (int i = 0; i < 48; ++i)
      pts.emplace_back(center.x + r * std::cos(2 * kPi * i / 48),
                       center.y + r * std::sin(2 * kPi * i / 48));
    return pts;
  };
  fillSupersampled(img, {{disc(radius_px + 2), haloColor(color, style)},
                         {disc(radius_px), coreColor(color, style)}});
}

// Optical blur and sensor noise over the whole frame (seeded: same seed, same image).
// Noise values are drawn from a table of 4096 Gaussian samples, five 12-bit indices per
// 64-bit draw: statistically Gaussian enough for a detector test, and ~10x faster.
inline void degrade(cv::Mat& img, double blur_sigma_px, double noise_sigma_dn, uint64_t seed) {
  if (blur_sigma_px > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), blur_sigma_px);
  if (noise_sigma_dn <= 0) return;
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> gauss(0.f, static_cast<float>(noise_sigma_dn));
  std::vector<float> table(4096);
  for (float& v : table) v = gauss(rng);
  uint64_t bits = 0;
  int left = 0;
  for (int y = 0; y < img.rows; ++y) {
    uchar* p = img.ptr<uchar>(y);
    for (int x = 0; x < img.cols * img.channels(); ++x) {
      if (left == 0) {
        bits = rng();
        left = 5;
      }
      p[x] = cv::saturate_cast<uchar>(p[x] + table[bits & 4095u]);
      bits >>= 12;
      --left;
    }
  }
}

inline cv::Mat darkFrame(const CameraCalibration& cam, double background_dn = 10.0) {
  return cv::Mat(cam.height, cam.width, CV_8UC3, cv::Scalar::all(background_dn));
}

struct SyntheticFrame {
  cv::Mat bgr;
  std::vector<std::array<cv::Point2f, 4>> keypoints;  // one per armor, in the order given
};

// A dark low-exposure frame holding the given armors.
inline SyntheticFrame renderArmors(const CameraCalibration& cam,
                                   const std::vector<ArmorSpec>& armors, double blur_sigma_px = 0.0,
                                   double noise_sigma_dn = 0.0, uint64_t seed = 1,
                                   const BarStyle& style = {}) {
  SyntheticFrame f{darkFrame(cam), {}};
  for (const auto& a : armors) f.keypoints.push_back(drawArmor(f.bgr, cam, a, style));
  degrade(f.bgr, blur_sigma_px, noise_sigma_dn, seed);
  return f;
}

}  // namespace synthetic
