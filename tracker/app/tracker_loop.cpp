#include <fcntl.h>
#include <poll.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

#include "tracker/drivers/serial_log.hpp"
#include "tracker/drivers/serial_port.hpp"
#include "tracker/app/tracker_loop.hpp"

namespace tracker::drivers {

namespace {

constexpr int kPollMs = 20;  // loop cadence while idle: reconnects, sync requests, stop

int64_t hostNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Grabs frames on its own thread so a blocking grab never delays reading the serial port
// (sync replies and IMU arrivals are stamped when they are read). Keeps only the newest
// frame: a slow tracker drops frames instead of falling behind. (The simulator sends the
// next frame only after the ack, so it never loses one.)
class CameraPump {
 public:
  explicit CameraPump(CameraDriver& camera) : camera_(camera) {
    if (::pipe2(wake_, O_NONBLOCK | O_CLOEXEC) != 0) throw DriverError("cannot create a pipe");
    thread_ = std::thread([this] { loop(); });
  }
  ~CameraPump() {
    stop_ = true;
    thread_.join();
    ::close(wake_[0]);
    ::close(wake_[1]);
  }
  int wakeFd() const { return wake_[0]; }
  void clearWake() {
    char buf[64];
    while (::read(wake_[0], buf, sizeof(buf)) > 0) {
    }
  }
  bool take(CameraFrame& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!has_frame_) return false;
    out = std::move(frame_);
    has_frame_ = false;
    return true;
  }
  bool ended() const { return ended_; }
  std::string error() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }
  uint64_t dropped() const { return dropped_; }

 private:
  void loop() {
    try {
      while (!stop_) {
        CameraFrame f;
        const GrabStatus status = camera_.grab(f, 100);
        if (status == GrabStatus::Timeout) continue;
        if (status == GrabStatus::EndOfStream) break;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (has_frame_) ++dropped_;
          frame_ = std::move(f);
          has_frame_ = true;
        }
        wake();
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = e.what();
    }
    ended_ = true;
    wake();
  }
  void wake() {
    const char c = 1;
    [[maybe_unused]] const ssize_t n = ::write(wake_[1], &c, 1);
  }

  CameraDriver& camera_;
  int wake_[2] = {-1, -1};
  std::thread thread_;
  std::atomic<bool> stop_{false}, ended_{false};
  mutable std::mutex mutex_;
  CameraFrame frame_;
  bool has_frame_ = false;
  std::string error_;
  std::atomic<uint64_t> dropped_{0};
};

class LiveLoop {
 public:
  LiveLoop(const AppOptions& options, const TrackerConfig& config, CameraDriver& camera)
      : camera_(camera), processor_(options.processing, config) {
    if (!options.serial_path.empty())
      serial_ =
          std::make_unique<SerialPort>(options.serial_path, SerialPortOptions{options.baud, 0.5});
    if (!options.record_path.empty())
      recorder_ = std::make_unique<SerialLogWriter>(options.record_path);
  }

  int run(const std::atomic<bool>& stop) {
    if (serial_) serial_->ensureOpen();
    CameraPump pump(camera_);
    while (!stop) {
      if (serial_) serial_->ensureOpen();
      // A lockstep simulator plays the clock: serial bytes are buffered as they come (so
      // the port never fills up) but handed on, and sync requests sent, only with its
      // frames, at the times it gives.
      const bool lockstep = camera_.lockstep();
      if (!lockstep) write(processor_.syncRequestIfDue(hostNowNs()));
      pollfd fds[2] = {{pump.wakeFd(), POLLIN, 0}, {serialFd(), POLLIN, 0}};
      ::poll(fds, 2, kPollMs);
      if (fds[1].revents) {
        if (lockstep)
          pullSerial();
        else
          readSerial();
      }
      if (fds[0].revents) pump.clearWake();
      CameraFrame frame;
      while (pump.take(frame)) handle(frame);
      if (pump.ended()) {
        CameraFrame last;
        while (pump.take(last)) handle(last);
        processor_.summary();
        if (!pump.error().empty()) {
          spdlog::error("camera {}: {}", camera_.name(), pump.error());
          return kExitRuntimeError;
        }
        spdlog::info("camera {}: end of stream", camera_.name());
        return kExitOk;
      }
    }
    spdlog::info("stopping on signal");
    processor_.summary();
    return kExitOk;
  }

 private:
  int serialFd() const { return serial_ && serial_->isOpen() ? serial_->fd() : -1; }

  // Appends what the port has now to unread_; false when nothing came.
  bool pullSerial() {
    if (!serial_ || !serial_->isOpen()) return false;
    const size_t before = unread_.size();
    serial_->readAvailable(unread_);  // on error it closed the port; still use what came
    serial_bytes_read_ += static_cast<uint32_t>(unread_.size() - before);
    return unread_.size() > before;
  }

  void readSerial() {
    if (pullSerial()) deliver(unread_.size(), hostNowNs());
  }

  // Hands the first `count` unread bytes to the processor as read at host_ns.
  void deliver(size_t count, int64_t host_ns) {
    count = std::min(count, unread_.size());
    if (count == 0) return;
    if (recorder_) recorder_->writeBytes(host_ns, unread_.data(), count);
    processor_.onBytes(unread_.data(), count, host_ns);
    unread_.erase(unread_.begin(), unread_.begin() + static_cast<std::ptrdiff_t>(count));
  }

  // Lockstep rule: every byte the simulator wrote before the frame is decoded before it,
  // each chunk at the host time the simulator says it arrived.
  void readLockstepSerial(const LockstepClock& clock) {
    constexpr int kTimeoutMs = 5000;
    for (int waited = 0; serial_bytes_read_ != clock.serial_bytes && serialFd() >= 0 && waited < kTimeoutMs;
         waited += 10) {
      pollfd p{serialFd(), POLLIN, 0};
      if (::poll(&p, 1, 10) > 0) pullSerial();
    }
    if (serial_bytes_read_ != clock.serial_bytes)
      spdlog::warn("lockstep: {} serial bytes received before the frame, the simulator sent {}",
                   serial_bytes_read_, clock.serial_bytes);
    for (const SerialArrival& a : clock.arrivals) {
      deliver(static_cast<uint32_t>(a.bytes_end - serial_bytes_delivered_), a.host_ns);
      serial_bytes_delivered_ = a.bytes_end;
    }
    deliver(unread_.size(), clock.host_now_ns);  // anything the arrivals did not cover
    serial_bytes_delivered_ = serial_bytes_read_;
  }

  void handle(const CameraFrame& frame) {
    int64_t now = 0;
    if (frame.lockstep) {
      readLockstepSerial(*frame.lockstep);
      now = frame.lockstep->host_now_ns;
      write(processor_.syncRequestIfDue(now));
    } else {
      readSerial();
      now = hostNowNs();
    }
    const FrameAnswer answer = processor_.process(frame, now);
    write(answer.serial);
    camera_.frameHandled(frame, {serial_bytes_written_, answer.processed ? &processor_.diagnostics() : nullptr});
    if (recorder_) recorder_->writeFrame({frame.seq, frame.stamp_ns, now});
  }

  void write(const std::vector<uint8_t>& bytes) {
    if (bytes.empty() || !serial_ || !serial_->isOpen()) return;
    if (serial_->writeAll(bytes.data(), bytes.size())) serial_bytes_written_ += static_cast<uint32_t>(bytes.size());
  }

  CameraDriver& camera_;
  FrameProcessor processor_;
  std::unique_ptr<SerialPort> serial_;
  std::unique_ptr<SerialLogWriter> recorder_;
  std::vector<uint8_t> unread_;            // read from the port, not yet handed on
  uint32_t serial_bytes_read_ = 0;         // since start, mod 2^32
  uint32_t serial_bytes_delivered_ = 0;    // of those, handed to the processor
  uint32_t serial_bytes_written_ = 0;      // since start, mod 2^32
};

}  // namespace

int runLive(const AppOptions& options, const TrackerConfig& config, CameraDriver& camera,
            const std::atomic<bool>& stop) {
  LiveLoop loop(options, config, camera);
  try {
    return loop.run(stop);
  } catch (const FrameSizeMismatch& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
}

int runReplay(const AppOptions& options, const TrackerConfig& config, CameraDriver& camera,
              const std::atomic<bool>& stop) {
  SerialLogReader log(options.replay_path);
  FrameProcessor processor(options.processing, config);
  std::unique_ptr<SerialPort> serial;
  if (!options.serial_path.empty()) {
    serial =
        std::make_unique<SerialPort>(options.serial_path, SerialPortOptions{options.baud, 0.5});
    serial->ensureOpen();
  }
  SerialLogRecord record;
  bool have_record = log.next(record);
  const int64_t first_ns = have_record ? record.host_t_ns : 0;
  if (log.frames().empty())
    spdlog::warn("--replay {}: no {}.frames; placing frames by the video's own times",
                 options.replay_path, options.replay_path);
  try {
    for (size_t i = 0; !stop; ++i) {
      CameraFrame frame;
      const GrabStatus status = camera.grab(frame, 100);
      if (status == GrabStatus::EndOfStream) break;
      if (status == GrabStatus::Timeout) continue;
      int64_t handled_ns = first_ns + frame.stamp_ns;
      frame.stamp_ns = handled_ns;
      if (i < log.frames().size()) {
        frame.stamp_ns = log.frames()[i].stamp_ns;
        handled_ns = log.frames()[i].handled_ns;
      }
      while (have_record && record.host_t_ns <= handled_ns) {
        processor.onBytes(record.bytes.data(), record.bytes.size(), record.host_t_ns);
        have_record = log.next(record);
      }
      const FrameAnswer answer = processor.process(frame, handled_ns);
      if (!answer.serial.empty() && serial && serial->isOpen()) serial->writeAll(answer.serial.data(), answer.serial.size());
    }
  } catch (const FrameSizeMismatch& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  processor.summary();
  return kExitOk;
}

}  // namespace tracker::drivers
