#include "sim/sensors/physical_camera.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

namespace sim {
namespace {

// An emitter-pass pixel of 255 is this many times the emitter's nominal colour
// (OffscreenRenderer::kEmitterScale; repeated here so the model needs no renderer).
constexpr double kEmitterPassScale = 2.0;
constexpr int kBlock = 8;     // emitter search grid, px
constexpr int kGlowDown = 4;  // the wide glow is blurred at 1/4 resolution
constexpr double kPsfReachSigmas = 3.0;

void validateSensor(const SensorSpec& s) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("camera.sensor: " + what);
  };
  auto positive = [&](const char* key, double v) {
    if (!(v > 0.0)) fail(fmt::format("{} must be > 0, got {}", key, v));
  };
  auto nonNegative = [&](const char* key, double v) {
    if (!(v >= 0.0)) fail(fmt::format("{} must be >= 0, got {}", key, v));
  };
  nonNegative("led_radiance", s.led_radiance);
  nonNegative("psf_core_sigma_px", s.psf_core_sigma_px);
  nonNegative("glow_sigma_px", s.glow_sigma_px);
  nonNegative("defocus_px", s.defocus_px);
  nonNegative("read_noise_e", s.read_noise_e);
  nonNegative("row_readout_us", s.row_readout_us);
  positive("full_well_e", s.full_well_e);
  if (!(s.glow_fraction >= 0.0 && s.glow_fraction < 1.0))
    fail(fmt::format("glow_fraction must be in [0, 1), got {}", s.glow_fraction));
  if (!(s.vignetting > 0.0 && s.vignetting <= 1.0))
    fail(fmt::format("vignetting must be in (0, 1], got {}", s.vignetting));
  if (!(s.dark_offset_dn >= 0.0 && s.dark_offset_dn < 255.0))
    fail(fmt::format("dark_offset_dn must be in [0, 255), got {}", s.dark_offset_dn));
  if (!std::isfinite(s.gain_db)) fail("gain_db must be finite");
  if (s.emitter_subframes < 1)
    fail(fmt::format("emitter_subframes must be >= 1, got {}", s.emitter_subframes));
  for (double m : s.crosstalk)
    if (!(m >= 0.0 && m <= 2.0))
      fail(fmt::format("crosstalk entries must be in [0, 2], got {}", m));
}

// RGGB: which BGR channel the filter over pixel (x, y) passes.
inline int cfaChannel(int x, int y) {
  if ((y & 1) == 0) return (x & 1) == 0 ? 2 : 1;
  return (x & 1) == 0 ? 1 : 0;
}

// Relative illumination (1 at the centre, `corner` at the corners): (1 + a r^2)^-2, the
// cos^4-like falloff of a simple lens, r = 1 at the corner.
cv::Mat vignettingMap(int w, int h, double corner) {
  const double a = 1.0 / std::sqrt(corner) - 1.0;
  const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0;
  const double r_max2 = cx * cx + cy * cy;
  cv::Mat map(h, w, CV_32F);
  for (int y = 0; y < h; ++y) {
    float* row = map.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / r_max2;
      const double q = 1.0 + a * r2;
      row[x] = static_cast<float>(1.0 / (q * q));
    }
  }
  return map;
}

// Time bins of the renders: each owns the span halfway to its neighbours (the ends mirror
// their inner half).
std::vector<std::pair<double, double>> timeBins(const std::vector<TimedRender>& renders) {
  std::vector<std::pair<double, double>> bins(renders.size());
  for (size_t k = 0; k < renders.size(); ++k) {
    const double t = renders[k].t;
    const double before = k > 0 ? 0.5 * (t - renders[k - 1].t) : -1.0;
    const double after = k + 1 < renders.size() ? 0.5 * (renders[k + 1].t - t) : -1.0;
    bins[k] = {t - (before >= 0 ? before : after), t + (after >= 0 ? after : before)};
  }
  return bins;
}

// dst = (or +=) w x the colour filter's sample of each pixel of the BGR row `src`.
template <bool kAdd>
void mosaicRow(const uchar* src, int w, int y, float wk, float* dst) {
  const int off0 = cfaChannel(0, y), off1 = cfaChannel(1, y);
  int x = 0;
#if CV_SIMD128
  // 16 pixels a step: split B, G, R; even pixels take channel off0, odd ones off1. The same
  // products and sums as the scalar loop.
  const cv::v_uint8x16 even(255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0);
  const cv::v_float32x4 vw = cv::v_setall_f32(wk);
  for (; x + 16 <= w; x += 16) {
    cv::v_uint8x16 c[3];
    cv::v_load_deinterleave(src + 3 * x, c[0], c[1], c[2]);
    cv::v_uint16x8 half[2];
    cv::v_expand(cv::v_select(even, c[off0], c[off1]), half[0], half[1]);
    for (int h = 0; h < 2; ++h) {
      cv::v_uint32x4 q[2];
      cv::v_expand(half[h], q[0], q[1]);
      for (int k = 0; k < 2; ++k) {
        float* d = dst + x + 8 * h + 4 * k;
        const cv::v_float32x4 f = cv::v_cvt_f32(cv::v_reinterpret_as_s32(q[k])) * vw;
        cv::v_store(d, kAdd ? cv::v_load(d) + f : f);
      }
    }
  }
#endif
  for (; x + 1 < w; x += 2) {
    const float a = wk * src[3 * x + off0], b = wk * src[3 * x + 3 + off1];
    dst[x] = kAdd ? dst[x] + a : a;
    dst[x + 1] = kAdd ? dst[x + 1] + b : b;
  }
  if (w & 1) dst[w - 1] = (kAdd ? dst[w - 1] : 0.f) + wk * src[3 * (w - 1) + off0];
}

}  // namespace

void PhysicalCamera::validate(const SensorSpec& sensor) { validateSensor(sensor); }

PhysicalCamera::PhysicalCamera(const CameraSpec& spec)
    : spec_(spec),
      s_(spec.sensor),
      noise_(NoiseField::shared(static_cast<size_t>(spec.width) * spec.height *
                                (spec.sensor.bayer ? 1 : 3))) {
  validateSensor(s_);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      crosstalk_bgr_(i, j) =
          static_cast<float>(s_.crosstalk[static_cast<size_t>((2 - i) * 3 + (2 - j))]);
  core_sigma_ = std::hypot(s_.psf_core_sigma_px, s_.defocus_px);
  glow_sigma_ = std::hypot(s_.glow_sigma_px, s_.defocus_px);
  reach_px_ = static_cast<int>(std::ceil(kPsfReachSigmas * std::max(core_sigma_, glow_sigma_))) +
              2 * kGlowDown;
  e_per_ref_dn_ = s_.full_well_e / 255.0 * spec.exposure_ms / kReferenceExposureMs;
  const double gain = spec.gain * std::pow(10.0, s_.gain_db / 20.0);
  dn_per_e_ = 255.0 / s_.full_well_e * gain;
  cv::Mat v = vignettingMap(spec.width, spec.height, s_.vignetting) * e_per_ref_dn_;
  if (s_.bayer) {
    electrons_per_dn_ = v;
  } else {
    cv::merge(std::vector<cv::Mat>{v, v, v}, electrons_per_dn_);
  }
}

std::vector<double> PhysicalCamera::subframeOffsets(int n) const {
  const double span = spec_.exposure_ms * 1e-3 + (spec_.height - 1) * s_.row_readout_us * 1e-6;
  std::vector<double> t;
  for (int i = 0; i < n; ++i) t.push_back(-span / 2 + (i + 0.5) * span / n);
  return t;
}

cv::Mat PhysicalCamera::rowWeights(const std::vector<TimedRender>& renders) const {
  const int n = static_cast<int>(renders.size());
  cv::Mat w(spec_.height, n, CV_32F, cv::Scalar(1.0f / static_cast<float>(std::max(n, 1))));
  if (n <= 1) return w;
  const auto bins = timeBins(renders);
  const double half_exposure = spec_.exposure_ms * 1e-3 / 2;
  const double row_s = s_.row_readout_us * 1e-6;
  for (int r = 0; r < spec_.height; ++r) {
    const double centre = (r - (spec_.height - 1) / 2.0) * row_s;
    const double lo = centre - half_exposure, hi = centre + half_exposure;
    double total = 0.0;
    std::vector<double> overlap(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
      const auto& b = bins[static_cast<size_t>(k)];
      overlap[static_cast<size_t>(k)] =
          std::max(0.0, std::min(hi, b.second) - std::max(lo, b.first));
      total += overlap[static_cast<size_t>(k)];
    }
    float* row = w.ptr<float>(r);
    if (total <= 0.0) {  // window between renders: the nearest one
      int best = 0;
      for (int k = 1; k < n; ++k)
        if (std::abs(renders[static_cast<size_t>(k)].t - centre) <
            std::abs(renders[static_cast<size_t>(best)].t - centre))
          best = k;
      for (int k = 0; k < n; ++k) row[k] = k == best ? 1.f : 0.f;
    } else {
      for (int k = 0; k < n; ++k)
        row[k] = static_cast<float>(overlap[static_cast<size_t>(k)] / total);
    }
  }
  return w;
}

std::vector<cv::Rect> PhysicalCamera::emitterRegions(
    const std::vector<TimedRender>& emitters) const {
  std::vector<cv::Rect> regions;
  if (emitters.empty()) return regions;
  const int gw = (spec_.width + kBlock - 1) / kBlock, gh = (spec_.height + kBlock - 1) / kBlock;
  cv::Mat grid = cv::Mat::zeros(gh, gw, CV_8U);
  for (const TimedRender& e : emitters) {
    const cv::Mat bytes = e.image.reshape(1);  // H x 3W
    for (int gy = 0; gy < gh; ++gy) {
      const int y0 = gy * kBlock, y1 = std::min(spec_.height, y0 + kBlock);
      const cv::Mat band = bytes.rowRange(y0, y1);
      if (cv::countNonZero(band) == 0) continue;  // most bands: one SIMD pass, no emitter
      uchar* cells = grid.ptr<uchar>(gy);
      for (int y = y0; y < y1; ++y) {
        const uchar* p = bytes.ptr<uchar>(y);
        for (int x = 0; x < bytes.cols; ++x)
          if (p[x]) cells[x / (3 * kBlock)] = 255;
      }
    }
  }
  if (cv::countNonZero(grid) == 0) return regions;
  const int pad = (reach_px_ + kBlock - 1) / kBlock;
  cv::dilate(grid, grid, cv::getStructuringElement(cv::MORPH_RECT, {2 * pad + 1, 2 * pad + 1}));
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(grid, labels, stats, centroids, 8);
  const cv::Rect frame(0, 0, spec_.width, spec_.height);
  for (int i = 1; i < count; ++i) {
    const cv::Rect g(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                     stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    regions.push_back(cv::Rect(g.x * kBlock, g.y * kBlock, g.width * kBlock, g.height * kBlock) &
                      frame);
  }
  // Bounding boxes of separate components may still overlap: merge until disjoint, so that
  // no emitter pixel is counted twice.
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < regions.size() && !merged; ++i)
      for (size_t j = i + 1; j < regions.size() && !merged; ++j)
        if ((regions[i] & regions[j]).area() > 0) {
          regions[i] |= regions[j];
          regions.erase(regions.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
  }
  return regions;
}

cv::Mat PhysicalCamera::emitterIrradiance(const std::vector<TimedRender>& emitters,
                                          const cv::Mat& weights, const cv::Rect& region) const {
  // Emitter-pass DN to irradiance in lit-render DN at the reference exposure.
  const double to_irradiance = kEmitterPassScale * s_.led_radiance;
  cv::Mat acc = cv::Mat::zeros(region.size(), CV_32FC3), f;
  const bool rolling = s_.row_readout_us > 0.0;
  for (size_t k = 0; k < emitters.size(); ++k) {
    const float w0 = weights.at<float>(region.y, static_cast<int>(k));
    emitters[k].image(region).convertTo(f, CV_32F, to_irradiance * (rolling ? 1.0 : w0));
    if (rolling) {
      for (int r = 0; r < region.height; ++r)
        f.row(r) *= weights.at<float>(region.y + r, static_cast<int>(k));
    }
    acc += f;
  }
  cv::transform(acc, acc, crosstalk_bgr_);
  cv::Mat core;
  if (core_sigma_ > 0.0)
    cv::GaussianBlur(acc, core, cv::Size(0, 0), core_sigma_);
  else
    core = acc;
  if (s_.glow_fraction <= 0.0 || glow_sigma_ <= 0.0) return core;
  cv::Mat small, glow;
  const cv::Size small_size((region.width + kGlowDown - 1) / kGlowDown,
                            (region.height + kGlowDown - 1) / kGlowDown);
  cv::resize(acc, small, small_size, 0, 0, cv::INTER_AREA);
  cv::GaussianBlur(small, small, cv::Size(0, 0), glow_sigma_ / kGlowDown);
  cv::resize(small, glow, region.size(), 0, 0, cv::INTER_LINEAR);
  // resize keeps the mean value per area, so energy is kept up to the rounding of the size.
  cv::Mat out;
  cv::addWeighted(core, 1.0 - s_.glow_fraction, glow, s_.glow_fraction, 0.0, out);
  return out;
}

PhysicalCamera::Light PhysicalCamera::gather(const std::vector<TimedRender>& lit,
                                             const std::vector<TimedRender>& emitters) const {
  if (lit.empty()) throw std::invalid_argument("camera: no lit render to expose");
  for (const auto* set : {&lit, &emitters})
    for (const TimedRender& r : *set)
      if (r.image.type() != CV_8UC3 || r.image.cols != spec_.width || r.image.rows != spec_.height)
        throw std::invalid_argument(
            fmt::format("camera: renders must be CV_8UC3 {}x{}, got type {} {}x{}", spec_.width,
                        spec_.height, r.image.type(), r.image.cols, r.image.rows));
  Light light;
  light.lit_w = rowWeights(lit);
  for (const TimedRender& r : lit) {
    cv::Mat img = r.image;
    if (s_.defocus_px > 0.0) {
      cv::Mat blurred;  // never write into the caller's render
      cv::GaussianBlur(img, blurred, cv::Size(0, 0), s_.defocus_px);
      img = blurred;
    }
    light.lit.push_back(img);
  }
  if (!emitters.empty()) {
    const cv::Mat emit_w = rowWeights(emitters);
    for (const cv::Rect& region : emitterRegions(emitters))
      light.emitters.emplace_back(region, emitterIrradiance(emitters, emit_w, region));
  }
  return light;
}

void PhysicalCamera::irradianceRows(const Light& light, int y0, cv::Mat& band) const {
  const int w = spec_.width;
  // The first lit render sets the band (0 + x is x: the same sum as from zero).
  for (size_t k = 0; k < light.lit.size(); ++k) {
    for (int r = 0; r < band.rows; ++r) {
      const int y = y0 + r;
      const float wk = light.lit_w.at<float>(y, static_cast<int>(k));
      const uchar* src = light.lit[k].ptr<uchar>(y);
      float* dst = band.ptr<float>(r);
      if (s_.bayer) {
        if (k == 0)
          mosaicRow<false>(src, w, y, wk, dst);
        else
          mosaicRow<true>(src, w, y, wk, dst);
      } else {
        for (int i = 0; i < 3 * w; ++i) dst[i] = (k == 0 ? 0.f : dst[i]) + wk * src[i];
      }
    }
  }
  // The emitter light, sampled through the colour filter (or all of it without one).
  for (const auto& [region, bgr] : light.emitters) {
    const int r0 = std::max(y0, region.y), r1 = std::min(y0 + band.rows, region.y + region.height);
    for (int y = r0; y < r1; ++y) {
      const float* src = bgr.ptr<float>(y - region.y);
      float* dst = band.ptr<float>(y - y0) + region.x * (s_.bayer ? 1 : 3);
      if (s_.bayer) {
        for (int c = 0; c < region.width; ++c) dst[c] += src[3 * c + cfaChannel(region.x + c, y)];
      } else {
        for (int c = 0; c < 3 * region.width; ++c) dst[c] += src[c];
      }
    }
  }
}

cv::Mat PhysicalCamera::sensorIrradiance(const std::vector<TimedRender>& lit,
                                         const std::vector<TimedRender>& emitters) const {
  cv::Mat raw(spec_.height, spec_.width, s_.bayer ? CV_32F : CV_32FC3);
  irradianceRows(gather(lit, emitters), 0, raw);
  return raw;
}

// Per sample: electrons e = irradiance x (vignetting x exposure); noise e + sqrt(e + read^2) z;
// the full well clips; DN = e x dn_per_e + dark offset, rounded and saturated to 8 bits. One
// pass with SIMD (4 vectors a step), the same formula in scalar code for the tail.
void PhysicalCamera::digitiseRows(const cv::Mat& band, int y0, const float* z, cv::Mat out) const {
  const int n = band.cols * band.channels();
  const float read_var = static_cast<float>(s_.read_noise_e * s_.read_noise_e);
  const float full_well = static_cast<float>(s_.full_well_e);
  const float k_dn = static_cast<float>(dn_per_e_), offset = static_cast<float>(s_.dark_offset_dn);
  for (int r = 0; r < band.rows; ++r) {
    const int y = y0 + r;
    const float* irr = band.ptr<float>(r);
    const float* gain = electrons_per_dn_.ptr<float>(y);
    const float* zr = z + static_cast<size_t>(y) * n;
    uchar* dst = out.ptr<uchar>(r);
    int i = 0;
#if CV_SIMD
    const int L = cv::v_float32::nlanes;
    const cv::v_float32 v_read = cv::vx_setall_f32(read_var), v_well = cv::vx_setall_f32(full_well),
                        v_k = cv::vx_setall_f32(k_dn), v_off = cv::vx_setall_f32(offset);
    auto dn = [&](int j) {
      const cv::v_float32 e = cv::vx_load(irr + j) * cv::vx_load(gain + j);
      const cv::v_float32 noisy = cv::v_fma(cv::v_sqrt(e + v_read), cv::vx_load(zr + j), e);
      return cv::v_round(cv::v_fma(cv::v_min(noisy, v_well), v_k, v_off));
    };
    for (; i + 4 * L <= n; i += 4 * L) {
      const cv::v_uint16 lo = cv::v_pack_u(dn(i), dn(i + L));
      const cv::v_uint16 hi = cv::v_pack_u(dn(i + 2 * L), dn(i + 3 * L));
      cv::v_store(dst + i, cv::v_pack(lo, hi));
    }
#endif
    for (; i < n; ++i) {
      const float e = irr[i] * gain[i];
      const float noisy = std::fma(std::sqrt(e + read_var), zr[i], e);
      dst[i] =
          cv::saturate_cast<uchar>(cvRound(std::fma(std::min(noisy, full_well), k_dn, offset)));
    }
  }
}

cv::Mat PhysicalCamera::digitise(const cv::Mat& irradiance, std::mt19937_64& rng) const {
  if (irradiance.size() != electrons_per_dn_.size() ||
      irradiance.type() != electrons_per_dn_.type())
    throw std::invalid_argument("camera: irradiance does not match the sensor");
  cv::Mat out(irradiance.size(), s_.bayer ? CV_8U : CV_8UC3);
  digitiseRows(irradiance, 0, noise_->window(rng()), out);
  return out;
}

cv::Mat PhysicalCamera::demosaic(const cv::Mat& raw) {
  if (raw.channels() == 3) return raw.clone();
  cv::Mat bgr;
  cv::demosaicing(raw, bgr, cv::COLOR_BayerBG2BGR);  // OpenCV's name for an RGGB sensor
  return bgr;
}

// sensorIrradiance then digitise, a band of rows at a time: the frame's float irradiance
// never exists whole (its band stays in cache), the same numbers as the two stages.
cv::Mat PhysicalCamera::expose(const std::vector<TimedRender>& lit,
                               const std::vector<TimedRender>& emitters,
                               std::mt19937_64& rng) const {
  const Light light = gather(lit, emitters);
  const float* z = noise_->window(rng());
  cv::Mat raw(spec_.height, spec_.width, s_.bayer ? CV_8U : CV_8UC3);
  constexpr int kRows = 8;
  cv::Mat band(kRows, spec_.width, s_.bayer ? CV_32F : CV_32FC3);
  for (int y0 = 0; y0 < spec_.height; y0 += kRows) {
    cv::Mat rows = band.rowRange(0, std::min(kRows, spec_.height - y0));
    irradianceRows(light, y0, rows);
    digitiseRows(rows, y0, z, raw.rowRange(y0, y0 + rows.rows));
  }
  return demosaic(raw);
}

}  // namespace sim
