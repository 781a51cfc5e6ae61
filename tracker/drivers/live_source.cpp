#include "tracker/drivers/live_source.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace tracker::drivers {

namespace {

constexpr int kPollMs = 20;  // round cadence while idle: reconnects, sync requests, stop
constexpr int kGrabTimeoutMs = 100;

int64_t hostNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

// Grabs frames on its own thread so a blocking grab never delays reading the serial port
// (sync replies and IMU arrivals are stamped when they are read). Keeps only the newest
// frame: a slow tracker drops frames instead of falling behind.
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

 private:
  void loop() {
    try {
      while (!stop_) {
        CameraFrame f;
        const GrabStatus status = camera_.grab(f, kGrabTimeoutMs);
        if (status == GrabStatus::Timeout) continue;
        if (status == GrabStatus::EndOfStream) break;
        {
          std::lock_guard<std::mutex> lock(mutex_);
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
};

LiveSource::LiveSource(std::unique_ptr<CameraDriver> camera, const SourceOptions& options)
    : camera_(std::move(camera)) {
  if (!options.serial_path.empty())
    serial_ =
        std::make_unique<SerialPort>(options.serial_path, SerialPortOptions{options.baud, 0.5});
}

LiveSource::~LiveSource() = default;

void LiveSource::open(const std::atomic<bool>&) {
  camera_->open();
  if (serial_) serial_->ensureOpen();
  pump_ = std::make_unique<CameraPump>(*camera_);
}

bool LiveSource::pullSerial() {
  if (!serial_ || !serial_->isOpen()) return false;
  const size_t before = unread_.size();
  serial_->readAvailable(unread_);  // on error it closed the port; still use what came
  return unread_.size() > before;
}

SourceEvent LiveSource::serialEvent() {
  SourceEvent e;
  e.kind = EventKind::Serial;
  e.host_ns = hostNowNs();
  e.bytes.swap(unread_);
  return e;
}

SourceEvent LiveSource::next() {
  if (phase_ == Phase::Tick) {
    if (serial_) serial_->ensureOpen();
    phase_ = Phase::Poll;
    SourceEvent e;
    e.kind = EventKind::Tick;
    e.host_ns = hostNowNs();
    return e;
  }
  if (phase_ == Phase::Poll) {
    const int serial_fd = serial_ && serial_->isOpen() ? serial_->fd() : -1;
    pollfd fds[2] = {{pump_->wakeFd(), POLLIN, 0}, {serial_fd, POLLIN, 0}};
    ::poll(fds, 2, kPollMs);
    if (fds[0].revents) pump_->clearWake();
    phase_ = Phase::Frames;
    if (fds[1].revents && pullSerial()) return serialEvent();
  }
  if (!held_) {
    CameraFrame f;
    if (pump_->take(f)) held_ = std::move(f);
  }
  if (held_) {
    if (pullSerial()) return serialEvent();  // what came before the frame is decoded first
    SourceEvent e;
    e.kind = EventKind::Frame;
    e.frame = std::move(*held_);
    held_.reset();
    e.host_ns = hostNowNs();
    return e;
  }
  phase_ = Phase::Tick;
  SourceEvent e;
  if (pump_->ended()) {
    CameraFrame last;
    if (pump_->take(last)) {  // stored just before the end
      held_ = std::move(last);
      phase_ = Phase::Frames;
      return e;  // Idle: the frame comes next
    }
    e.kind = EventKind::End;
    const std::string error = pump_->error();
    e.failed = !error.empty();
    e.message = "camera " + camera_->name() + ": " + (e.failed ? error : "end of stream");
  }
  return e;
}

bool LiveSource::write(const uint8_t* data, size_t size) {
  return serial_ && serial_->isOpen() && serial_->writeAll(data, size);
}

RecordingSource::RecordingSource(std::unique_ptr<EventSource> inner, const std::string& path)
    : inner_(std::move(inner)), writer_(path) {}

SourceEvent RecordingSource::next() {
  SourceEvent e = inner_->next();
  if (e.kind == EventKind::Serial && !e.bytes.empty())
    writer_.writeBytes(e.host_ns, e.bytes.data(), e.bytes.size());
  if (e.kind == EventKind::Frame) frame_ = {e.frame.seq, e.frame.stamp_ns, e.host_ns};
  return e;
}

void RecordingSource::frameDone(const FrameOutcome& outcome) {
  inner_->frameDone(outcome);
  writer_.writeFrame(frame_);
}

}  // namespace tracker::drivers
