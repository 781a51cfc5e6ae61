#include "tracker/drivers/replay_source.hpp"

#include <spdlog/spdlog.h>

namespace tracker::drivers {

namespace {
constexpr int kGrabTimeoutMs = 100;
}  // namespace

ReplaySource::ReplaySource(std::unique_ptr<CameraDriver> camera, const SourceOptions& options)
    : camera_(std::move(camera)), log_path_(options.replay_path), log_(options.replay_path) {
  if (!options.serial_path.empty())
    serial_ =
        std::make_unique<SerialPort>(options.serial_path, SerialPortOptions{options.baud, 0.5});
}

void ReplaySource::open(const std::atomic<bool>&) {
  camera_->open();
  if (serial_) serial_->ensureOpen();
  have_record_ = log_.next(record_);
  first_ns_ = have_record_ ? record_.host_t_ns : 0;
  if (log_.frames().empty())
    spdlog::warn("--replay {}: no {}.frames; placing frames by the video's own times", log_path_,
                 log_path_);
}

SourceEvent ReplaySource::next() {
  if (pending_.empty()) {
    SourceEvent frame;
    frame.kind = EventKind::Frame;
    const GrabStatus status = camera_->grab(frame.frame, kGrabTimeoutMs);
    if (status == GrabStatus::EndOfStream) {
      SourceEvent end;
      end.kind = EventKind::End;
      return end;
    }
    if (status == GrabStatus::Timeout) return {};
    frame.host_ns = first_ns_ + frame.frame.stamp_ns;
    frame.frame.stamp_ns = frame.host_ns;
    if (frames_ < log_.frames().size()) {
      frame.frame.stamp_ns = log_.frames()[frames_].stamp_ns;
      frame.host_ns = log_.frames()[frames_].handled_ns;
    }
    ++frames_;
    while (have_record_ && record_.host_t_ns <= frame.host_ns) {
      SourceEvent bytes;
      bytes.kind = EventKind::Serial;
      bytes.host_ns = record_.host_t_ns;
      bytes.bytes = std::move(record_.bytes);
      pending_.push_back(std::move(bytes));
      have_record_ = log_.next(record_);
    }
    pending_.push_back(std::move(frame));
  }
  SourceEvent e = std::move(pending_.front());
  pending_.pop_front();
  return e;
}

bool ReplaySource::write(const uint8_t* data, size_t size) {
  return serial_ && serial_->isOpen() && serial_->writeAll(data, size);
}

}  // namespace tracker::drivers
