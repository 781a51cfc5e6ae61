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
#include <vector>

namespace tracker {
struct FrameDiagnostics;
}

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

// A serial chunk's arrival on the host clock: the bytes up to bytes_end (running count since
// start, mod 2^32) arrived at host_ns.
struct SerialArrival {
  uint32_t bytes_end = 0;
  int64_t host_ns = 0;
};

// What a lockstep simulator says with each frame: it plays the host's clock, so "now" and
// the arrival time of every serial byte since the previous frame come from it.
struct LockstepClock {
  int64_t host_now_ns = 0;     // the frame's delivery, host clock
  uint32_t serial_bytes = 0;   // bytes written to the serial port before the frame, mod 2^32
  std::vector<SerialArrival> arrivals;  // in order; the last ends at serial_bytes
};

struct CameraFrame {
  cv::Mat bgr;           // CV_8UC3
  int64_t stamp_ns = 0;  // mid-exposure, host monotonic clock
  uint64_t seq = 0;      // the driver's frame counter
  std::optional<LockstepClock> lockstep;  // simulators only
};

// What became of a handled frame, for the lockstep ack.
struct FrameOutcome {
  uint32_t serial_bytes_written = 0;              // since start, mod 2^32
  const FrameDiagnostics* diagnostics = nullptr;  // null: the frame was not processed
};

enum class GrabStatus { Frame, Timeout, EndOfStream };

class CameraDriver {
 public:
  virtual ~CameraDriver() = default;

  // Opens the device; throws DriverError with a message naming it when that fails.
  virtual void open() = 0;
  // Waits up to about timeout_ms for the next frame. Timeout lets the caller check for
  // shutdown; EndOfStream ends the program normally (file replay done, simulator gone).
  virtual GrabStatus grab(CameraFrame& frame, int timeout_ms) = 0;
  // Returns false when the device refuses (the value is then unchanged).
  virtual bool setExposure(double exposure_ms) = 0;
  virtual std::string name() const = 0;
  // True for a lockstep simulator: its frames carry the host clock (CameraFrame::lockstep),
  // and the serial port is read only when a frame says what arrived.
  virtual bool lockstep() const { return false; }
  // Called after the tracker handled `frame` and wrote its answer to the serial port.
  // Only the simulator stream answers (its lockstep ack); real cameras ignore it.
  virtual void frameHandled(const CameraFrame& frame, const FrameOutcome& outcome) {
    (void)frame;
    (void)outcome;
  }
};

}  // namespace tracker::drivers
