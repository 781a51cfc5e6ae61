// armor_tracker's loop: one loop over an event source (tracker/drivers/event_source.hpp), live,
// replay or the simulator's, running the FrameProcessor. Serial bytes go to the processor
// at the times the source gives, a Tick asks for a clock-sync request, a frame is processed
// and its answer written back through the source, which then hears what came of it.
#pragma once

#include <atomic>
#include <string>

#include "tracker/app/frame_processor.hpp"
#include "tracker/drivers/event_source.hpp"
#include "tracker/drivers/source_registry.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace tracker::drivers {

struct AppOptions {
  std::string camera_uri;
  SourceOptions source;  // serial port, camera settings, --record / --replay
  FrameProcessorParams processing;
};

// Exit statuses of armor_tracker.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeError = 1;
inline constexpr int kExitBadInput = 2;

class TrackerLoop {
 public:
  TrackerLoop(const FrameProcessorParams& params, const TrackerConfig& config, EventSource& source)
      : source_(source), processor_(params, config) {}

  // Runs until `stop` is set or the source ends; returns an exit status (kExitBadInput for a
  // frame the calibration does not describe). DriverError from the source propagates.
  int run(const std::atomic<bool>& stop);
  // Handles one event; false for End.
  bool handle(SourceEvent& event);

  const FrameProcessor& processor() const { return processor_; }

 private:
  void write(const std::vector<uint8_t>& bytes);

  EventSource& source_;
  FrameProcessor processor_;
  uint32_t serial_bytes_written_ = 0;  // since start, mod 2^32
};

}  // namespace tracker::drivers
