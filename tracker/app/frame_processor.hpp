// Everything armor_tracker does between a camera frame (host clock) and the serial port,
// whoever moves the bytes: the live loop, an offline replay, or the simulator's in-process
// link (which runs exactly this class, so inproc and the binary compute the same thing).
// It owns the Tracker, its feeder, the MCU link and the clock mapper; it reads no clock
// itself: callers pass host times.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "tracker/drivers/camera_driver.hpp"
#include "tracker/drivers/clock_mapper.hpp"
#include "tracker/drivers/mcu_link.hpp"
#include "tracker/pipeline/tracker.hpp"
#include "tracker/pipeline/tracker_feeder.hpp"

namespace tracker::drivers {

// A frame the config's calibration does not describe: PnP would be silently wrong.
class FrameSizeMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FrameProcessorParams {
  double sync_period_ms = 100.0;  // SyncRequest period, host clock
  ClockMapperParams clock;
};

struct FrameAnswer {
  bool processed = false;       // false: skipped, the MCU clock is not known yet
  std::vector<uint8_t> serial;  // to write to the MCU: the AimCommand frame, if any
};

class FrameProcessor {
 public:
  FrameProcessor(const FrameProcessorParams& params, const TrackerConfig& config);

  // Serial bytes from the MCU, read at host time host_arrival_ns.
  void onBytes(const uint8_t* data, size_t size, int64_t host_arrival_ns) {
    link_.onBytes(data, size, host_arrival_ns);
  }
  // A SyncRequest frame when sync_period_ms has passed since the last one (else empty).
  std::vector<uint8_t> syncRequestIfDue(int64_t host_now_ns);
  // Maps the frame onto the MCU clock and runs the tracker; throws FrameSizeMismatch.
  FrameAnswer process(const CameraFrame& frame, int64_t host_now_ns);

  const FrameDiagnostics& diagnostics() const { return tracker_.diagnostics(); }
  const ClockMapper& mapper() const { return mapper_; }
  // Logs frame, serial and clock counters.
  void summary() const;

 private:
  void checkSize(const CameraFrame& frame) const;
  void logFrame(const CameraFrame& frame, const std::optional<AimCommand>& command);

  FrameProcessorParams params_;
  Tracker tracker_;
  TrackerFeeder feeder_;
  ClockMapper mapper_;
  McuLink link_;
  std::optional<int64_t> last_sync_ns_;
  uint64_t frames_ = 0, frames_with_detections_ = 0;
  int64_t last_host_now_ns_ = 0;
  bool waiting_logged_ = false;
};

}  // namespace tracker::drivers
