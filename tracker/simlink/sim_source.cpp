#include "tracker/simlink/sim_source.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <thread>

#include "tracker/simlink/diagnostics_wire.hpp"

namespace tracker::drivers {

namespace {

constexpr double kConnectRetrySeconds = 5.0;
constexpr int kWaitMs = 100;  // longest wait in one next(): the loop checks its stop flag
// Longest wait for the serial bytes a frame announces (the pty is slower than the socket).
constexpr auto kSerialWait = std::chrono::seconds(5);

}  // namespace

SimSource::SimSource(std::string socket_path, const SourceOptions& options)
    : path_(std::move(socket_path)), buffer_(simstream::kHeaderSize) {
  sockaddr_un addr{};
  if (path_.size() >= sizeof(addr.sun_path))
    throw DriverError("camera sim:" + path_ + ": socket path longer than " +
                      std::to_string(sizeof(addr.sun_path) - 1) + " characters");
  if (!options.serial_path.empty())
    serial_ =
        std::make_unique<SerialPort>(options.serial_path, SerialPortOptions{options.baud, 0.5});
}

SimSource::~SimSource() {
  if (fd_ >= 0) ::close(fd_);
}

std::string SimSource::description() const {
  return "sim:" + path_ + " (lockstep: the simulator plays the host clock)";
}

void SimSource::open(const std::atomic<bool>& stop) {
  // The simulator may still be starting: retry for a few seconds.
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kConnectRetrySeconds);
  std::string last_error;
  while (!stop) {
    if (tryConnect(last_error)) {
      spdlog::info("camera sim:{}: connected", path_);
      if (serial_) serial_->ensureOpen();
      return;
    }
    if (std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (stop) return;  // the loop sees the flag first
  throw DriverError("camera sim:" + path_ + ": cannot connect within " +
                    std::to_string(int(kConnectRetrySeconds)) + " s: " + last_error);
}

bool SimSource::tryConnect(std::string& error) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    error = std::strerror(errno);
    return false;
  }
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path_.c_str(), path_.size());
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    error = std::strerror(errno);
    ::close(fd);
    return false;
  }
  fd_ = fd;
  return true;
}

SourceEvent SimSource::next() {
  if (pending_.empty()) {
    if (fd_ < 0) return end(false, "");
    if (serial_) serial_->ensureOpen();
    try {
      if (stage_ != Stage::Serial) {
        pollfd fds[2] = {{fd_, POLLIN, 0}, {serialFd(), POLLIN, 0}};
        ::poll(fds, 2, kWaitMs);
        // Serial bytes are buffered as they come (so the port never fills up) but handed
        // on only with the frame that says when they arrived.
        if (fds[1].revents) pullSerial();
        if (fds[0].revents && !readStream())
          return end(false, "camera sim:" + path_ + ": end of stream");
      }
      if (stage_ == Stage::Serial && serialComplete()) emitFrame();
    } catch (const DriverError& e) {
      return end(true, e.what());
    }
    if (pending_.empty()) return {};  // Idle
  }
  SourceEvent e = std::move(pending_.front());
  pending_.pop_front();
  return e;
}

void SimSource::pullSerial() {
  if (serialFd() < 0) return;
  const size_t before = unread_.size();
  serial_->readAvailable(unread_);  // on error it closed the port; still use what came
  serial_bytes_read_ += static_cast<uint32_t>(unread_.size() - before);
}

bool SimSource::readStream() {
  while (stage_ != Stage::Serial) {
    uint8_t* dst = stage_ == Stage::Image ? frame_.bgr.data : buffer_.data();
    const size_t size = stage_ == Stage::Image ? header_.imageBytes() : buffer_.size();
    if (got_ < size) {
      const ssize_t n = ::recv(fd_, dst + got_, size - got_, MSG_DONTWAIT);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;  // the rest later
      if (n <= 0) {
        if (n < 0) spdlog::warn("camera sim:{}: read error: {}", path_, std::strerror(errno));
        if (stage_ != Stage::Header || got_ > 0)
          spdlog::warn("camera sim:{}: stream ended inside a frame", path_);
        else
          spdlog::info("camera sim:{}: the simulator closed the stream", path_);
        return false;
      }
      got_ += static_cast<size_t>(n);
    }
    if (got_ == size) advance();
  }
  return true;
}

void SimSource::advance() {
  got_ = 0;
  if (stage_ == Stage::Header) {
    const std::optional<simstream::SimFrameHeader> header = simstream::decodeHeader(buffer_.data());
    if (!header)
      throw DriverError("camera sim:" + path_ +
                        ": bad frame header (magic/version/reserved or size out of range)");
    header_ = *header;
    buffer_.assign(size_t{header_.arrivals} * simstream::kArrivalSize, 0);
    stage_ = Stage::Arrivals;
  } else if (stage_ == Stage::Arrivals) {
    arrivals_.clear();
    for (uint32_t i = 0; i < header_.arrivals; ++i) {
      const std::optional<simstream::SerialArrival> arrival =
          simstream::decodeArrival(&buffer_[size_t{i} * simstream::kArrivalSize]);
      if (!arrival)
        throw DriverError("camera sim:" + path_ + ": frame " + std::to_string(header_.seq) +
                          ", serial arrival " + std::to_string(i) + ": reserved word not 0");
      arrivals_.push_back(*arrival);
    }
    frame_.bgr.create(static_cast<int>(header_.height), static_cast<int>(header_.width), CV_8UC3);
    stage_ = Stage::Image;
  } else {
    frame_.stamp_ns = header_.stamp_ns;
    frame_.seq = header_.seq;
    serial_deadline_ = std::chrono::steady_clock::now() + kSerialWait;
    stage_ = Stage::Serial;
  }
}

bool SimSource::serialComplete() {
  const auto limit = std::min(
      serial_deadline_, std::chrono::steady_clock::now() + std::chrono::milliseconds(kWaitMs));
  while (serial_bytes_read_ != header_.serial_bytes && serialFd() >= 0) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= limit) return now >= serial_deadline_;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(limit - now).count();
    pollfd p{serialFd(), POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(std::max<int64_t>(left, 1))) > 0) pullSerial();
  }
  return true;
}

// Every byte the simulator wrote before the frame is handed on before it, each chunk at
// the host time the simulator says it arrived.
void SimSource::emitFrame() {
  if (serial_bytes_read_ != header_.serial_bytes)
    spdlog::warn("lockstep: {} serial bytes received before the frame, the simulator sent {}",
                 serial_bytes_read_, header_.serial_bytes);
  for (const simstream::SerialArrival& a : arrivals_) {
    deliver(static_cast<uint32_t>(a.bytes_end - serial_bytes_delivered_), a.host_ns);
    serial_bytes_delivered_ = a.bytes_end;
  }
  deliver(unread_.size(), header_.host_now_ns);  // anything the arrivals did not cover
  serial_bytes_delivered_ = serial_bytes_read_;
  SourceEvent tick;
  tick.kind = EventKind::Tick;
  tick.host_ns = header_.host_now_ns;
  pending_.push_back(std::move(tick));
  SourceEvent frame;
  frame.kind = EventKind::Frame;
  frame.host_ns = header_.host_now_ns;
  frame.frame = std::move(frame_);
  frame_ = CameraFrame{};
  pending_.push_back(std::move(frame));
  stage_ = Stage::Header;
  buffer_.assign(simstream::kHeaderSize, 0);
  got_ = 0;
}

void SimSource::deliver(size_t count, int64_t host_ns) {
  count = std::min(count, unread_.size());
  if (count == 0) return;
  SourceEvent e;
  e.kind = EventKind::Serial;
  e.host_ns = host_ns;
  e.bytes.assign(unread_.begin(), unread_.begin() + static_cast<std::ptrdiff_t>(count));
  unread_.erase(unread_.begin(), unread_.begin() + static_cast<std::ptrdiff_t>(count));
  pending_.push_back(std::move(e));
}

SourceEvent SimSource::end(bool failed, const std::string& message) {
  SourceEvent e;
  e.kind = EventKind::End;
  e.failed = failed;
  e.message = message;
  return e;
}

bool SimSource::write(const uint8_t* data, size_t size) {
  return serialFd() >= 0 && serial_->writeAll(data, size);
}

void SimSource::frameDone(const FrameOutcome& outcome) {
  const std::vector<uint8_t> diagnostics =
      outcome.diagnostics ? encodeDiagnostics(*outcome.diagnostics) : std::vector<uint8_t>{};
  const auto ack = simstream::encodeAck(
      {header_.seq, outcome.serial_bytes_written, static_cast<uint32_t>(diagnostics.size())});
  std::vector<uint8_t> reply(ack.begin(), ack.end());
  reply.insert(reply.end(), diagnostics.begin(), diagnostics.end());
  size_t done = 0;
  while (done < reply.size()) {
    const ssize_t n = ::send(fd_, reply.data() + done, reply.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      spdlog::warn("camera sim:{}: cannot send ack: {}", path_, std::strerror(errno));
      return;
    }
    done += static_cast<size_t>(n);
  }
}

TRACKER_REGISTER_SOURCE(sim,
                        "sim:SOCKET         the simulator's frame stream (Unix socket, lockstep)",
                        [](const std::string& target, const SourceOptions& options) {
                          return std::make_unique<SimSource>(target, options);
                        });

}  // namespace tracker::drivers
