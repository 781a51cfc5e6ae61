// What armor_tracker's one loop (tracker/app/tracker_loop.hpp) runs over: a source of events
// on the host's clock. The loop asks for the next event, writes its serial bytes to the MCU
// through the source, and tells the source after each frame what came of it. A source owns
// its devices and its clock: the live source reads the camera, the serial port and the
// steady clock; a replay reads a video and a serial log; the simulator's source (registered
// by URI, tracker/drivers/source_registry.hpp) plays the host clock itself.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tracker/drivers/camera_driver.hpp"

namespace tracker {
struct FrameDiagnostics;
}

namespace tracker::drivers {

enum class EventKind {
  Frame,   // a camera frame; host_ns is "now" while it is handled
  Serial,  // bytes from the MCU, read at host_ns
  Tick,    // the host clock reached host_ns: time for periodic work (clock-sync requests)
  Idle,    // nothing happened (within about 100 ms): lets the loop check its stop flag
  End,     // the source is done; the loop returns
};

struct SourceEvent {
  EventKind kind = EventKind::Idle;
  int64_t host_ns = 0;         // Frame, Serial, Tick
  CameraFrame frame;           // Frame
  std::vector<uint8_t> bytes;  // Serial
  bool failed = false;         // End: a runtime failure (exit status 1), else a normal end
  std::string message;         // End: why, for the log (may be empty)
};

// What became of a Frame event, told to the source once the loop wrote its answer.
struct FrameOutcome {
  uint32_t serial_bytes_written = 0;              // through write(), since start, mod 2^32
  const FrameDiagnostics* diagnostics = nullptr;  // null: the frame was not processed
};

class EventSource {
 public:
  virtual ~EventSource() = default;

  // Opens the devices; throws DriverError with a message naming the one that failed. A
  // source that waits for a device gives up (returns) when `stop` is set.
  virtual void open(const std::atomic<bool>& stop) = 0;
  // The next event. Returns within about 100 ms (Idle when nothing happened), so the caller
  // can stop on a signal whatever the devices do.
  virtual SourceEvent next() = 0;
  // Writes bytes to the MCU; false when they were not written (no port, or it failed).
  virtual bool write(const uint8_t* data, size_t size) = 0;
  // After each Frame event, once the loop has written its answer.
  virtual void frameDone(const FrameOutcome& outcome) { (void)outcome; }
  // For the start-up log line: the camera and how the clock is kept.
  virtual std::string description() const = 0;
};

}  // namespace tracker::drivers
