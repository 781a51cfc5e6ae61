#include "sim/realism/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "tracker/core/strict_yaml.hpp"

namespace sim::realism {

namespace {

using tracker::ConfigError;

std::vector<double> numbers(const YAML::Node& node, const std::string& file,
                            const std::string& key) {
  if (!node.IsSequence()) throw ConfigError(file, key, "expected a list of numbers");
  std::vector<double> out;
  for (const YAML::Node& v : node) {
    double x = 0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, x) || !std::isfinite(x))
      throw ConfigError(file, key, "expected a list of finite numbers");
    out.push_back(x);
  }
  return out;
}

// `key.data` of a matrix node (OpenCV's !!opencv-matrix and ROS's plain mapping look alike).
std::vector<double> matrixData(const YAML::Node& root, const std::string& file,
                               const std::string& key, const std::vector<size_t>& sizes) {
  const YAML::Node m = root[key];
  if (!m) throw ConfigError(file, key, "missing (expected a matrix with a data: list)");
  if (!m.IsMap() || !m["data"]) throw ConfigError(file, key + ".data", "missing");
  std::vector<double> data = numbers(m["data"], file, key + ".data");
  for (size_t n : sizes)
    if (data.size() == n) return data;
  std::string expected;
  for (size_t n : sizes) expected += (expected.empty() ? "" : " or ") + std::to_string(n);
  throw ConfigError(file, key + ".data",
                    fmt::format("expected {} numbers, got {}", expected, data.size()));
}

int optionalSize(const YAML::Node& root, const std::string& file, const std::string& key) {
  const YAML::Node v = root[key];
  if (!v) return 0;
  int x = 0;
  if (!v.IsScalar() || !YAML::convert<int>::decode(v, x) || x < 1 || x > 100000)
    throw ConfigError(file, key, "expected a whole number of pixels in [1, 100000]");
  return x;
}

// OpenCV's FileStorage writes a "%YAML:1.0" line and !!opencv-matrix tags; yaml-cpp rejects
// the first, the second is harmless.
std::string withoutOpenCvHeader(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  if (s.rfind("%YAML:", 0) == 0) s = s.substr(std::min(s.size(), s.find('\n')));
  return s;
}

double positive(const YAML::Node& node, const std::string& file, const std::string& key) {
  double x = 0;
  if (!node || !node.IsScalar() || !YAML::convert<double>::decode(node, x) || !(x > 0) ||
      !(x < 1000))
    throw ConfigError(file, key, "expected a number in (0, 1000) mm");
  return x;
}

Calibration nominalFrom(const YAML::Node& node, const std::string& file) {
  if (!node.IsMap()) throw ConfigError(file, "nominal", "expected {focal_mm, sensor_width_mm}");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (key != "focal_mm" && key != "sensor_width_mm")
      throw ConfigError(file, "nominal." + key, "unknown key (expected focal_mm, sensor_width_mm)");
  }
  Calibration c;
  c.nominal_focal_mm = positive(node["focal_mm"], file, "nominal.focal_mm");
  c.nominal_sensor_width_mm = positive(node["sensor_width_mm"], file, "nominal.sensor_width_mm");
  c.distortion = cv::Mat::zeros(1, 5, CV_64F);
  c.source = fmt::format("{} (nominal: {} mm lens, {} mm wide sensor, centred)", file,
                         c.nominal_focal_mm, c.nominal_sensor_width_mm);
  return c;
}

}  // namespace

Calibration readCalibration(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError(path, "", "expected a calibration YAML file; it does not exist");
  const YAML::Node root = tracker::parseYaml(withoutOpenCvHeader(path), path);
  if (!root.IsMap()) throw ConfigError(path, "", "expected a mapping (camera_matrix: ...)");
  Calibration c;
  c.source = path;
  if (root["nominal"]) return nominalFrom(root["nominal"], path);
  c.image_size = {optionalSize(root, path, "image_width"),
                  optionalSize(root, path, "image_height")};
  const std::vector<double> k = matrixData(root, path, "camera_matrix", {9});
  c.K = cv::Matx33d(k.data());
  const double fx = c.K(0, 0), fy = c.K(1, 1);
  if (!(fx > 0 && fy > 0) || c.K(1, 0) != 0 || c.K(2, 0) != 0 || c.K(2, 1) != 0 || c.K(2, 2) != 1)
    throw ConfigError(path, "camera_matrix.data",
                      "expected [fx, s, cx, 0, fy, cy, 0, 0, 1] with fx, fy > 0");
  std::vector<double> d(5, 0.0);
  if (root["distortion_coefficients"])
    d = matrixData(root, path, "distortion_coefficients", {4, 5, 8, 12, 14});
  c.distortion = cv::Mat(d, true).reshape(1, 1);
  return c;
}

Calibration nominalCalibration(cv::Size image_size, double focal_mm, double sensor_width_mm) {
  Calibration c;
  c.image_size = image_size;
  const double f = focal_mm / sensor_width_mm * image_size.width;
  c.K =
      cv::Matx33d(f, 0, (image_size.width - 1) / 2.0, 0, f, (image_size.height - 1) / 2.0, 0, 0, 1);
  c.distortion = cv::Mat::zeros(1, 5, CV_64F);
  c.source = fmt::format("nominal: {} mm lens, {} mm wide sensor, centred, f = {:.0f} px", focal_mm,
                         sensor_width_mm, f);
  return c;
}

Calibration scaledTo(const Calibration& calibration, cv::Size image_size) {
  if (calibration.nominal_focal_mm > 0) {
    Calibration c = nominalCalibration(image_size, calibration.nominal_focal_mm,
                                       calibration.nominal_sensor_width_mm);
    c.nominal_focal_mm = calibration.nominal_focal_mm;
    c.nominal_sensor_width_mm = calibration.nominal_sensor_width_mm;
    c.source = calibration.source;
    return c;
  }
  if (calibration.image_size.area() == 0 || calibration.image_size == image_size)
    return calibration;
  Calibration c = calibration;
  const double sx = static_cast<double>(image_size.width) / calibration.image_size.width;
  const double sy = static_cast<double>(image_size.height) / calibration.image_size.height;
  c.K = cv::Matx33d(c.K(0, 0) * sx, c.K(0, 1) * sx, (c.K(0, 2) + 0.5) * sx - 0.5, 0, c.K(1, 1) * sy,
                    (c.K(1, 2) + 0.5) * sy - 0.5, 0, 0, 1);
  c.image_size = image_size;
  return c;
}

}  // namespace sim::realism
