// Offline replay (`--camera file:VIDEO --replay LOG`): the video's frames, each placed on the
// recorded host clock by LOG.frames, with the logged serial bytes before it at the times
// they were read. Answers go to --serial when given; no clock-sync requests (the replies
// are in the log already), so it sends no Tick events.
#pragma once

#include <deque>
#include <memory>
#include <string>

#include "tracker/drivers/event_source.hpp"
#include "tracker/drivers/serial_log.hpp"
#include "tracker/drivers/serial_port.hpp"
#include "tracker/drivers/source_registry.hpp"

namespace tracker::drivers {

class ReplaySource : public EventSource {
 public:
  // Throws DriverError when the log cannot be read or a serial setting is unusable.
  ReplaySource(std::unique_ptr<CameraDriver> camera, const SourceOptions& options);

  void open(const std::atomic<bool>& stop) override;
  SourceEvent next() override;
  bool write(const uint8_t* data, size_t size) override;
  std::string description() const override { return camera_->name(); }

 private:
  std::unique_ptr<CameraDriver> camera_;
  std::string log_path_;
  SerialLogReader log_;
  std::unique_ptr<SerialPort> serial_;
  SerialLogRecord record_;
  bool have_record_ = false;
  int64_t first_ns_ = 0;  // the log's first record: the video's time 0 without LOG.frames
  size_t frames_ = 0;
  std::deque<SourceEvent> pending_;
};

}  // namespace tracker::drivers
