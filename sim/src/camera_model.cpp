#include "sim/camera_model.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace sim {
namespace {

void validate(const CameraSpec& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("camera: " + what); };
  if (c.width < 16 || c.height < 16) fail(fmt::format("resolution must be at least 16x16, got {}x{}", c.width, c.height));
  if (!(c.fovy_deg > 1.0 && c.fovy_deg < 170.0)) fail(fmt::format("fovy_deg must be in (1, 170), got {}", c.fovy_deg));
  if (!(c.exposure_ms > 0.0)) fail(fmt::format("exposure_ms must be > 0, got {}", c.exposure_ms));
  if (!(c.gain > 0.0)) fail(fmt::format("gain must be > 0, got {}", c.gain));
  if (c.blur_subframes < 1) fail(fmt::format("blur_subframes must be >= 1, got {}", c.blur_subframes));
  if (!(c.read_noise >= 0.0)) fail(fmt::format("read_noise must be >= 0, got {}", c.read_noise));
  for (double k : c.distortion) {
    if (!std::isfinite(k)) fail("distortion coefficients must be finite");
  }
}

// Fixed-point iteration of OpenCV's undistortion; 12 rounds converge far below 1e-3 px for
// the distortions of real armor-camera lenses.
const cv::TermCriteria kUndistortCriteria(cv::TermCriteria::COUNT, 12, 0.0);

}  // namespace

CameraModel::CameraModel(const CameraSpec& spec) : spec_(spec) {
  validate(spec);
  // MuJoCo 2.2.2 cameras have only fovy; pixels are square.
  const double fy = (spec.height / 2.0) / std::tan(spec.fovy_deg * M_PI / 360.0);
  const double cx = (spec.width - 1) / 2.0;
  const double cy = (spec.height - 1) / 2.0;
  K_ = cv::Matx33d(fy, 0, cx, 0, fy, cy, 0, 0, 1);
  dist_ = cv::Mat(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) {
    dist_.at<double>(0, i) = spec.distortion[static_cast<size_t>(i)];
    if (spec.distortion[static_cast<size_t>(i)] != 0.0) has_distortion_ = true;
  }
  if (has_distortion_) buildDistortionMaps();
}

tracker::CameraCalibration CameraModel::calibration() const {
  tracker::CameraCalibration c;
  c.width = spec_.width;
  c.height = spec_.height;
  c.K = K_;
  c.dist = spec_.distortion;
  return c;
}

// For every output (distorted) pixel, the undistorted render location it images.
void CameraModel::buildDistortionMaps() {
  const int w = spec_.width, h = spec_.height;
  cv::Mat pixels(1, w * h, CV_64FC2);
  auto* p = pixels.ptr<cv::Vec2d>();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) p[v * w + u] = cv::Vec2d(u, v);
  }
  cv::Mat sources;
  cv::undistortPoints(pixels, sources, K_, dist_, cv::noArray(), K_, kUndistortCriteria);
  cv::Mat map_x(h, w, CV_32F), map_y(h, w, CV_32F);
  const auto* s = sources.ptr<cv::Vec2d>();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      map_x.at<float>(v, u) = static_cast<float>(s[v * w + u][0]);
      map_y.at<float>(v, u) = static_cast<float>(s[v * w + u][1]);
    }
  }
  // Fixed-point tables (1/32 px) remap several times faster than float ones.
  cv::convertMaps(map_x, map_y, map_fixed_, map_fraction_, CV_16SC2);
}

std::vector<double> CameraModel::subframeTimes(double t_mid) const {
  const int n = spec_.blur_subframes;
  const double exposure = spec_.exposure_ms * 1e-3;
  std::vector<double> times;
  for (int i = 0; i < n; ++i) times.push_back(t_mid - exposure / 2 + (i + 0.5) * exposure / n);
  return times;
}

cv::Mat CameraModel::combineSubframes(const std::vector<cv::Mat>& subframes) {
  if (subframes.empty()) throw std::invalid_argument("camera: no sub-frames to combine");
  const cv::Size size = subframes[0].size();
  cv::Mat sum = cv::Mat::zeros(size, CV_32FC3);
  for (const cv::Mat& f : subframes) {
    if (f.size() != size || f.type() != CV_8UC3) {
      throw std::invalid_argument("camera: sub-frames must all be CV_8UC3 of one size");
    }
    cv::accumulate(f, sum);
  }
  sum *= 1.0 / static_cast<double>(subframes.size());
  return sum;
}

cv::Mat CameraModel::distort(const cv::Mat& undistorted) const {
  if (!has_distortion_) return undistorted.clone();
  if (undistorted.cols != spec_.width || undistorted.rows != spec_.height) {
    throw std::invalid_argument(fmt::format("camera: image is {}x{}, camera is {}x{}", undistorted.cols,
                                            undistorted.rows, spec_.width, spec_.height));
  }
  cv::Mat out;
  cv::remap(undistorted, out, map_fixed_, map_fraction_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

cv::Mat CameraModel::expose(const std::vector<cv::Mat>& subframes, std::mt19937_64& rng) const {
  cv::Mat light;  // CV_32FC3, undistorted
  if (subframes.size() == 1) {
    if (subframes[0].type() != CV_8UC3) throw std::invalid_argument("camera: frames must be CV_8UC3");
    subframes[0].convertTo(light, CV_32F);
  } else {
    light = combineSubframes(subframes);
  }
  if (light.cols != spec_.width || light.rows != spec_.height) {
    throw std::invalid_argument(fmt::format("camera: frame is {}x{}, camera is {}x{}", light.cols, light.rows,
                                            spec_.width, spec_.height));
  }
  cv::Mat sensor = distort(light);
  sensor *= brightnessScale();
  // cv::RNG fills the noise field quickly; it is seeded from the caller's stream, so the
  // frame is a pure function of (sub-frames, rng state).
  const uint64_t noise_seed = rng();
  if (spec_.read_noise > 0.0) {
    cv::Mat noise(sensor.size(), CV_32FC3);
    cv::RNG noise_rng(noise_seed);
    noise_rng.fill(noise, cv::RNG::NORMAL, 0.0, spec_.read_noise);
    sensor += noise;
  }
  cv::Mat out;
  sensor.convertTo(out, CV_8U);  // rounds and saturates: bright light bars clip at 255
  return out;
}

cv::Mat CameraModel::expose(const cv::Mat& frame, std::mt19937_64& rng) const {
  return expose(std::vector<cv::Mat>{frame}, rng);
}

std::vector<cv::Point2d> CameraModel::project(const std::vector<cv::Point3d>& points_camera) const {
  std::vector<cv::Point2d> pixels;
  if (points_camera.empty()) return pixels;
  cv::projectPoints(points_camera, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K_, dist_, pixels);
  return pixels;
}

cv::Point2d CameraModel::undistortedSource(const cv::Point2d& distorted_pixel) const {
  std::vector<cv::Point2d> in{distorted_pixel}, out;
  cv::undistortPoints(in, out, K_, dist_, cv::noArray(), K_, kUndistortCriteria);
  return out[0];
}

}  // namespace sim
