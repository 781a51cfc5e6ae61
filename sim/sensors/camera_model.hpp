// The armor camera: pinhole intrinsics matching MuJoCo's render, exposure/gain, motion
// blur from sub-frames, lens distortion (OpenCV model) and Gaussian read noise.
//
// Pixel convention (OpenCV): pixel (u, v) has its centre at integer coordinates, so the
// principal point of a centred optical axis is ((w - 1) / 2, (h - 1) / 2); OpenGL puts
// pixel centres at half-integers of window coordinates, which is the same thing.
#pragma once

#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/world/scenario.hpp"
#include "tracker/core/types.hpp"

namespace sim {

// Exposure at which a render's pixel values pass through unchanged (gain 1). The arena's
// lighting is set so that at this exposure the light bars saturate and the rest is dark.
constexpr double kReferenceExposureMs = 2.0;

class CameraModel {
 public:
  // Throws std::invalid_argument on bad specs (resolution, fovy, exposure, gain, sub-frames,
  // noise).
  explicit CameraModel(const CameraSpec& spec);

  const CameraSpec& spec() const { return spec_; }
  const cv::Matx33d& K() const { return K_; }
  // What the tracker is given as its calibration (K + distortion).
  tracker::CameraCalibration calibration() const;
  bool hasDistortion() const { return has_distortion_; }
  // Linear pixel scale of exposure and gain relative to the reference exposure.
  double brightnessScale() const { return spec_.exposure_ms / kReferenceExposureMs * spec_.gain; }

  // Times at which to render the sub-frames of a frame whose exposure is centred at
  // t_mid: blur_subframes instants evenly spread across the exposure (midpoint rule).
  std::vector<double> subframeTimes(double t_mid) const;
  // Average of equally weighted sub-frames (CV_8UC3, same size) as CV_32FC3 (for callers
  // that want the blurred light; expose() sums them exactly in 16 bits itself).
  static cv::Mat combineSubframes(const std::vector<cv::Mat>& subframes);

  // The full sensor on undistorted renders: average the sub-frames, apply the lens
  // distortion, scale by exposure and gain, add read noise, round and saturate to 8 bits.
  // Noise comes from `rng`: one draw per frame seeds that frame's noise field.
  cv::Mat expose(const std::vector<cv::Mat>& subframes, std::mt19937_64& rng) const;
  cv::Mat expose(const cv::Mat& frame, std::mt19937_64& rng) const;
  // Only the lens: the distorted image of an undistorted one (any type, same size).
  cv::Mat distort(const cv::Mat& undistorted) const;

  // Camera-frame points (OpenCV axes) to distorted pixels.
  std::vector<cv::Point2d> project(const std::vector<cv::Point3d>& points_camera) const;
  // For a distorted pixel, where it comes from in the undistorted render (the remap source).
  cv::Point2d undistortedSource(const cv::Point2d& distorted_pixel) const;

 private:
  void buildDistortionMaps();
  cv::Mat quantize(const cv::Mat& sensor, float scale, std::mt19937_64& rng) const;

  CameraSpec spec_;
  cv::Matx33d K_;
  cv::Mat dist_;  // 1x5 CV_64F
  bool has_distortion_ = false;
  cv::Mat map_fixed_, map_fraction_;  // remap tables (fixed point) for the distorted output
};

}  // namespace sim
