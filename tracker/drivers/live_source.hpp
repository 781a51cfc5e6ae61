// The robot's event source: a camera driver (by URI, camera_registry.hpp) grabbed on its own
// thread, the MCU's serial port, and the host's steady clock. And RecordingSource, which
// writes what any source delivers to a serial log (`--record LOG`, serial_log.hpp).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tracker/drivers/event_source.hpp"
#include "tracker/drivers/serial_log.hpp"
#include "tracker/drivers/serial_port.hpp"
#include "tracker/drivers/source_registry.hpp"

namespace tracker::drivers {

class CameraPump;

class LiveSource : public EventSource {
 public:
  // Throws DriverError for a serial setting the port cannot use.
  LiveSource(std::unique_ptr<CameraDriver> camera, const SourceOptions& options);
  ~LiveSource() override;

  void open(const std::atomic<bool>& stop) override;
  // One round: a Tick at the host's now (for sync requests), then a wait of up to 20 ms for
  // the port or the camera, then the bytes read and the newest frame (bytes read before it
  // go first). End when the camera's stream ends or its thread failed.
  SourceEvent next() override;
  bool write(const uint8_t* data, size_t size) override;
  std::string description() const override { return camera_->name(); }

 private:
  enum class Phase { Tick, Poll, Frames };
  bool pullSerial();
  SourceEvent serialEvent();

  std::unique_ptr<CameraDriver> camera_;
  std::unique_ptr<SerialPort> serial_;
  std::unique_ptr<CameraPump> pump_;
  Phase phase_ = Phase::Tick;
  std::optional<CameraFrame> held_;  // taken from the pump, waiting behind serial bytes
  std::vector<uint8_t> unread_;
};

// Records the Serial events of `inner` (at the host times it gives) and, after each frame,
// its seq, stamp and handling time, so a replay puts the frame at the same place.
class RecordingSource : public EventSource {
 public:
  // Throws DriverError when the log files cannot be created.
  RecordingSource(std::unique_ptr<EventSource> inner, const std::string& path);

  void open(const std::atomic<bool>& stop) override { inner_->open(stop); }
  SourceEvent next() override;
  bool write(const uint8_t* data, size_t size) override { return inner_->write(data, size); }
  void frameDone(const FrameOutcome& outcome) override;
  std::string description() const override { return inner_->description(); }

 private:
  std::unique_ptr<EventSource> inner_;
  SerialLogWriter writer_;
  FrameLogEntry frame_;  // the frame being handled
};

}  // namespace tracker::drivers
