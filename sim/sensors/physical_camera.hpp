// The realistic camera's photometry, standalone (no World): an 8-bit lit render plus an
// emitter-pass render (sim/render/offscreen_renderer.hpp renderEmitters) become the sensor
// image of an industrial Bayer camera. In linear floating point, in this order:
//   1. HDR emitters: emitter coverage x colour x led_radiance, added to the lit render
//      (DN at the reference exposure, so the lit scene's white is 255);
//   2. spectral crosstalk of the LED light (3x3), so an overexposed red core turns white;
//   3. optics on the emitter light: narrow core + wide low glow PSF, defocus, vignetting;
//   4. sensor: exposure (ms) and gain (dB), full-well clip, shot + read noise, dark offset,
//      8-bit quantisation of a Bayer RGGB mosaic, bilinear demosaic; rolling shutter option.
// Emitter light is processed only in regions around emitter pixels (the rest of the frame
// is not lit by them). Parameter values and their sources: docs/camera-model.md.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/sensors/noise_field.hpp"
#include "sim/world/scenario.hpp"

namespace sim {

// Exposure at which a lit render's pixel values are the sensor's at 0 dB (DN/255 of full
// well): the arena's lighting is set for it.
constexpr double kReferenceExposureMs = 2.0;

// One render and when it was taken, relative to the middle of the exposure (s).
struct TimedRender {
  cv::Mat image;  // CV_8UC3, camera size
  double t = 0.0;
};

class PhysicalCamera {
 public:
  // Throws std::invalid_argument on a bad `spec.sensor` (validate() alone checks it).
  explicit PhysicalCamera(const CameraSpec& spec);
  static void validate(const SensorSpec& sensor);

  // Render times (relative to mid-exposure) for n sub-frames spread over the span every
  // row is exposed in (the exposure, plus the readout skew with a rolling shutter).
  std::vector<double> subframeOffsets(int n) const;

  // The whole chain. `lit` and `emitters` each hold >= 1 render (emitters may be empty:
  // no emitter in view); noise: one draw from `rng`.
  cv::Mat expose(const std::vector<TimedRender>& lit, const std::vector<TimedRender>& emitters,
                 std::mt19937_64& rng) const;

  // ---- stages, public for tests and benchmarks ----

  // Row weights (rows x renders, CV_32F, rows sum to 1): the share of each render's light
  // in each row's exposure window (box overlap of the renders' time bins with the window).
  cv::Mat rowWeights(const std::vector<TimedRender>& renders) const;
  // Regions (camera pixels) holding every emitter pixel, padded by the PSF's reach.
  std::vector<cv::Rect> emitterRegions(const std::vector<TimedRender>& emitters) const;
  // HDR emitter irradiance in one region after crosstalk and PSF (CV_32FC3, DN at the
  // reference exposure, BGR).
  cv::Mat emitterIrradiance(const std::vector<TimedRender>& emitters, const cv::Mat& weights,
                            const cv::Rect& region) const;
  // Irradiance at the sensor (DN at the reference exposure): the lit renders (weighted per
  // row, defocused), plus the emitters, sampled through the colour filter array (CV_32F) or
  // all three channels without the Bayer filter (CV_32FC3).
  cv::Mat sensorIrradiance(const std::vector<TimedRender>& lit,
                           const std::vector<TimedRender>& emitters) const;
  // Vignetting, exposure, full well, shot and read noise, gain, dark offset, 8-bit ADC
  // (CV_8U or CV_8UC3 like `irradiance`).
  cv::Mat digitise(const cv::Mat& irradiance, std::mt19937_64& rng) const;
  // Bilinear demosaic of an RGGB raw image to BGR (no-op copy for 3-channel input).
  static cv::Mat demosaic(const cv::Mat& raw);

  // Linear DN per electron at the ADC (0 dB: full well maps to 255), times the gain.
  double dnPerElectron() const { return dn_per_e_; }
  double electronsPerReferenceDn() const { return e_per_ref_dn_; }

 private:
  // One exposure's light before it is summed: the lit renders (defocused) with their row
  // weights, and each emitter region's irradiance.
  struct Light {
    std::vector<cv::Mat> lit;
    cv::Mat lit_w;
    std::vector<std::pair<cv::Rect, cv::Mat>> emitters;
  };
  Light gather(const std::vector<TimedRender>& lit, const std::vector<TimedRender>& emitters) const;
  // Rows [y0, y0 + band.rows) of the sensor irradiance into `band` (w wide, overwritten).
  void irradianceRows(const Light& light, int y0, cv::Mat& band) const;
  // Rows [y0, y0 + band.rows) of the ADC output from their irradiance `band`; `z`: the
  // frame's noise window.
  void digitiseRows(const cv::Mat& band, int y0, const float* z, cv::Mat out) const;

  CameraSpec spec_;
  SensorSpec s_;
  cv::Matx33f crosstalk_bgr_;
  double core_sigma_ = 0.0, glow_sigma_ = 0.0;
  int reach_px_ = 0;  // how far an emitter's PSF is followed
  double e_per_ref_dn_ = 0.0, dn_per_e_ = 0.0;
  cv::Mat electrons_per_dn_;  // vignetting x exposure, per pixel (CV_32F)
  std::shared_ptr<const NoiseField> noise_;
};

}  // namespace sim
