// The camera-driver interface of armor_tracker. A driver delivers BGR frames stamped with the
// host's monotonic clock (CLOCK_MONOTONIC, what std::chrono::steady_clock reads on Linux) at
// mid-exposure. Drivers register a URI scheme (camera_registry.hpp), so an industrial-camera
// SDK is added in one file without touching the tracker core (docs/deploy.md).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>
#include <string>

namespace tracker::drivers {

// Thrown for a URI or option a driver cannot use, or a device it cannot open; armor_tracker
// reports it and exits with status 2.
class DriverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Settings from the command line; unset ones keep the device's own.
struct CameraOptions {
  std::optional<double> exposure_ms;
  std::optional<double> gain;
  std::optional<int> width, height;
  std::optional<double> fps;
  // Subtracted from a driver's hardware stamp to get mid-exposure (e.g. V4L2 stamps the end
  // of readout on many UVC cameras).
  double stamp_delay_ms = 0.0;
};

struct CameraFrame {
  cv::Mat bgr;           // CV_8UC3
  int64_t stamp_ns = 0;  // mid-exposure, host monotonic clock
  uint64_t seq = 0;      // the driver's frame counter
};

enum class GrabStatus { Frame, Timeout, EndOfStream };

class CameraDriver {
 public:
  virtual ~CameraDriver() = default;

  // Opens the device; throws DriverError with a message naming it when that fails.
  virtual void open() = 0;
  // Waits up to about timeout_ms for the next frame. Timeout lets the caller check for
  // shutdown; EndOfStream ends the program normally (file replay done).
  virtual GrabStatus grab(CameraFrame& frame, int timeout_ms) = 0;
  // Returns false when the device refuses (the value is then unchanged).
  virtual bool setExposure(double exposure_ms) = 0;
  virtual std::string name() const = 0;
};

}  // namespace tracker::drivers
