// Intrinsics of a real camera: OpenCV/ROS-style calibration YAML (camera_calibration's
//   image_width, image_height, camera_matrix {rows, cols, data[9]},
//   distortion_coefficients {rows, cols, data[4..14]}), or nominal values from the image size
// and an assumed lens when a data set ships none: a YAML file with only
//   nominal: {focal_mm: 8.0, sensor_width_mm: 7.2}
// gives every image a centred pinhole camera with f = focal_mm / sensor_width_mm * width.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace sim::realism {

struct Calibration {
  cv::Size image_size;  // 0x0 when the file does not say
  cv::Matx33d K = cv::Matx33d::eye();
  cv::Mat distortion;  // 1xN CV_64F (N = 4, 5, 8), zeros when none
  std::string source;  // the file, or a description of the assumption
  // A nominal file: the lens and sensor assumed (K is made per image by scaledTo).
  double nominal_focal_mm = 0.0, nominal_sensor_width_mm = 0.0;
};

// Throws tracker::ConfigError naming the file, the key and what was expected.
Calibration readCalibration(const std::string& path);

// A pinhole camera of `image_size` with the principal point at the centre and square pixels:
// f = focal_mm / pixel_pitch_um * 1000 with the pitch that fits the image width onto a
// sensor `sensor_width_mm` wide.
Calibration nominalCalibration(cv::Size image_size, double focal_mm, double sensor_width_mm);

// The calibration for an image of `image_size`: a nominal one made for it; a file's scaled
// when the file names another size (a resized frame); else unchanged.
Calibration scaledTo(const Calibration& calibration, cv::Size image_size);

}  // namespace sim::realism
