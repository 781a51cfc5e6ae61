#include <fcntl.h>
#include <poll.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "tracker/drivers/mcu_link.hpp"
#include "tracker/drivers/serial_log.hpp"
#include "tracker/drivers/serial_port.hpp"
#include "tracker/drivers/tracker_app.hpp"
#include "tracker/tracker_feeder.hpp"

namespace tracker::drivers {

namespace {

constexpr int kPollMs = 20;  // loop cadence while idle: reconnects, sync requests, stop
constexpr uint64_t kSummaryEveryFrames = 1000;

int64_t hostNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// A frame the config's calibration does not describe: PnP would be silently wrong.
class FrameSizeMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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

// Everything between a frame (host clock) and the serial port: shared by live and replay.
class FrameProcessor {
 public:
  FrameProcessor(const AppOptions& options, const TrackerConfig& config)
      : options_(options),
        tracker_(config),
        feeder_(tracker_),
        mapper_(options.clock),
        link_(feeder_, mapper_) {}

  McuLink& link() { return link_; }
  ClockMapper& mapper() { return mapper_; }

  // Returns the AimCommand frames written for it (0 or 1).
  int process(const CameraFrame& frame, int64_t host_now_ns, SerialPort* serial) {
    checkSize(frame);
    ++frames_;
    last_host_now_ns_ = host_now_ns;
    int64_t t_capture = frame.stamp_ns, t_delivery = host_now_ns;
    if (options_.frame_clock == FrameClock::Host) {
      if (!mapper_.valid()) {
        if (!waiting_logged_)
          spdlog::warn(
              "frames skipped until the MCU clock is known (no IMU sample or sync reply yet)");
        waiting_logged_ = true;
        return 0;
      }
      t_capture = *mapper_.toMcu(frame.stamp_ns);
      t_delivery = *mapper_.toMcu(host_now_ns);
    } else {
      // Lockstep on the MCU clock: everything received so far was sent before the frame.
      t_delivery = std::max(frame.stamp_ns, link_.newestImuNs().value_or(frame.stamp_ns));
    }
    const std::optional<AimCommand> command = feeder_.pushFrame(frame.bgr, t_capture, t_delivery);
    logFrame(frame, command);
    if (!command) return 0;
    const std::vector<uint8_t> bytes = link_.encodeAim(*command);
    if (!serial || !serial->isOpen()) return 0;
    return serial->writeAll(bytes.data(), bytes.size()) ? 1 : 0;
  }

  void summary() const {
    const McuLinkCounters& c = link_.counters();
    const protocol::DecoderCounters& d = link_.decoderCounters();
    spdlog::info(
        "{} frames, {} with detections; serial: {} imu, {} status, {} sync replies, {} aim sent; "
        "decoder {} ok, {} crc failures, {} garbage bytes; clock {} (offset {:.3f} ms, drift "
        "{:.2f} ppm)",
        frames_, frames_with_detections_, c.imu, c.status, c.sync_replies, c.aim_sent, d.frames_ok,
        d.crc8_failures + d.crc16_failures, d.garbage_bytes, toString(mapper_.source()),
        mapper_.valid() ? mapper_.offsetNsAt(last_host_now_ns_) * 1e-6 : 0.0,
        mapper_.drift() * 1e6);
  }

 private:
  void checkSize(const CameraFrame& frame) const {
    const CameraCalibration& cam = tracker_.config().camera;
    if (frame.bgr.cols != cam.width || frame.bgr.rows != cam.height || frame.bgr.type() != CV_8UC3)
      throw FrameSizeMismatch("camera frame is " + std::to_string(frame.bgr.cols) + "x" +
                              std::to_string(frame.bgr.rows) +
                              " but the config's calibration is for " + std::to_string(cam.width) +
                              "x" + std::to_string(cam.height) + " (camera.width / camera.height)");
  }

  void logFrame(const CameraFrame& frame, const std::optional<AimCommand>& command) {
    const FrameDiagnostics& diag = tracker_.diagnostics();
    if (!diag.detections.empty()) ++frames_with_detections_;
    spdlog::debug("frame {}: {} armors, {} targets, state {}, {}", frame.seq,
                  diag.detections.size(), diag.targets.size(), toString(diag.state),
                  command ? (command->fire ? "aim + fire" : "aim") : "no attitude yet");
    if (frames_ % kSummaryEveryFrames == 0) summary();
  }

  const AppOptions& options_;
  Tracker tracker_;
  TrackerFeeder feeder_;
  ClockMapper mapper_;
  McuLink link_;
  uint64_t frames_ = 0, frames_with_detections_ = 0;
  int64_t last_host_now_ns_ = 0;
  bool waiting_logged_ = false;
};

class LiveLoop {
 public:
  LiveLoop(const AppOptions& options, const TrackerConfig& config, CameraDriver& camera)
      : options_(options), camera_(camera), processor_(options, config) {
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
      maybeSendSync();
      pollfd fds[2] = {{pump.wakeFd(), POLLIN, 0}, {serialFd(), POLLIN, 0}};
      ::poll(fds, 2, kPollMs);
      if (fds[1].revents) readSerial();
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

  void readSerial() {
    if (!serial_ || !serial_->isOpen()) return;
    buffer_.clear();
    serial_->readAvailable(buffer_);  // on error it closed the port; still use what came
    if (buffer_.empty()) return;
    serial_bytes_ += static_cast<uint32_t>(buffer_.size());
    const int64_t now = hostNowNs();
    if (recorder_) recorder_->writeBytes(now, buffer_.data(), buffer_.size());
    processor_.link().onBytes(buffer_.data(), buffer_.size(), now);
  }

  // Lockstep rule: every byte written before the frame was sent is decoded before it. When
  // the peer says how many that is, read exactly up to it; otherwise (a pty moves bytes to
  // the reader asynchronously) wait settle_ms after the last byte.
  void drainSerial(const CameraFrame& frame) {
    if (frame.serial_bytes_before) {
      readSerialUntil(*frame.serial_bytes_before);
      return;
    }
    readSerial();
    const int settle_ms = static_cast<int>(std::ceil(options_.settle_ms));
    while (serialFd() >= 0 && settle_ms > 0) {
      pollfd p{serialFd(), POLLIN, 0};
      if (::poll(&p, 1, settle_ms) <= 0) break;
      readSerial();
    }
  }

  void readSerialUntil(uint32_t total) {
    constexpr int kTimeoutMs = 5000;
    for (int waited = 0; serial_bytes_ != total && serialFd() >= 0 && waited < kTimeoutMs; waited += 10) {
      pollfd p{serialFd(), POLLIN, 0};
      if (::poll(&p, 1, 10) > 0) readSerial();
    }
    if (serial_bytes_ != total)
      spdlog::warn("lockstep: {} serial bytes received before the frame, the simulator sent {}", serial_bytes_, total);
  }

  void handle(const CameraFrame& frame) {
    drainSerial(frame);
    const int64_t now = hostNowNs();
    const int sent = processor_.process(frame, now, serial_.get());
    camera_.frameHandled(frame, sent);
    if (recorder_) recorder_->writeFrame({frame.seq, frame.stamp_ns, now});
  }

  void maybeSendSync() {
    if (options_.frame_clock != FrameClock::Host || !serial_ || !serial_->isOpen()) return;
    const int64_t now = hostNowNs();
    if (last_sync_ns_ && now - *last_sync_ns_ < std::llround(options_.sync_period_ms * 1e6)) return;
    last_sync_ns_ = now;
    const std::vector<uint8_t> bytes = processor_.link().encodeSyncRequest(hostNowNs());
    serial_->writeAll(bytes.data(), bytes.size());
  }

  const AppOptions& options_;
  CameraDriver& camera_;
  FrameProcessor processor_;
  std::unique_ptr<SerialPort> serial_;
  std::unique_ptr<SerialLogWriter> recorder_;
  std::vector<uint8_t> buffer_;
  std::optional<int64_t> last_sync_ns_;
  uint32_t serial_bytes_ = 0;  // received since start, mod 2^32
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
  FrameProcessor processor(options, config);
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
        processor.link().onBytes(record.bytes.data(), record.bytes.size(), record.host_t_ns);
        have_record = log.next(record);
      }
      processor.process(frame, handled_ns, serial.get());
    }
  } catch (const FrameSizeMismatch& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  processor.summary();
  return kExitOk;
}

}  // namespace tracker::drivers
