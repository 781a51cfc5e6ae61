// `sim:SOCKET`: frames from the simulator over a Unix-domain stream socket, one ack per
// frame (tracker/drivers/sim_frame_stream.hpp).
#include <poll.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "tracker/drivers/camera_registry.hpp"
#include "tracker/simlink/diagnostics_wire.hpp"
#include "tracker/simlink/sim_frame_stream.hpp"

namespace tracker::drivers {

namespace {

constexpr double kConnectRetrySeconds = 5.0;

class SimCamera : public CameraDriver {
 public:
  explicit SimCamera(std::string path) : path_(std::move(path)) {
    sockaddr_un addr{};
    if (path_.size() >= sizeof(addr.sun_path))
      throw DriverError("camera sim:" + path_ + ": socket path longer than " +
                        std::to_string(sizeof(addr.sun_path) - 1) + " characters");
  }
  ~SimCamera() override {
    if (fd_ >= 0) ::close(fd_);
  }

  void open() override {
    // The simulator may still be starting: retry for a few seconds.
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(kConnectRetrySeconds);
    std::string last_error;
    while (true) {
      if (tryConnect(last_error)) {
        spdlog::info("camera {}: connected", name());
        return;
      }
      if (std::chrono::steady_clock::now() >= deadline) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    throw DriverError("camera " + name() + ": cannot connect within " +
                      std::to_string(int(kConnectRetrySeconds)) + " s: " + last_error);
  }

  GrabStatus grab(CameraFrame& frame, int timeout_ms) override {
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, timeout_ms);
    if (ready == 0 || (ready < 0 && errno == EINTR)) return GrabStatus::Timeout;
    std::array<uint8_t, simstream::kHeaderSize> raw{};
    if (!readExact(raw.data(), raw.size(), true)) return GrabStatus::EndOfStream;
    const std::optional<simstream::SimFrameHeader> header = simstream::decodeHeader(raw.data());
    if (!header)
      throw DriverError("camera " + name() +
                        ": bad frame header (magic/version/reserved or size out of range)");
    LockstepClock clock;
    clock.host_now_ns = header->host_now_ns;
    clock.serial_bytes = header->serial_bytes;
    for (uint32_t i = 0; i < header->arrivals; ++i) {
      std::array<uint8_t, simstream::kArrivalSize> record{};
      if (!readExact(record.data(), record.size(), false)) return GrabStatus::EndOfStream;
      const std::optional<simstream::SerialArrival> arrival = simstream::decodeArrival(record.data());
      if (!arrival)
        throw DriverError("camera " + name() + ": frame " + std::to_string(header->seq) + ", serial arrival " +
                          std::to_string(i) + ": reserved word not 0");
      clock.arrivals.push_back({arrival->bytes_end, arrival->host_ns});
    }
    frame.bgr.create(static_cast<int>(header->height), static_cast<int>(header->width), CV_8UC3);
    if (!readExact(frame.bgr.data, header->imageBytes(), false)) return GrabStatus::EndOfStream;
    frame.stamp_ns = header->stamp_ns;
    frame.seq = header->seq;
    frame.lockstep = std::move(clock);
    return GrabStatus::Frame;
  }

  bool setExposure(double) override { return false; }  // the simulator's scenario owns exposure

  std::string name() const override { return "sim:" + path_; }

  bool lockstep() const override { return true; }

  void frameHandled(const CameraFrame& frame, const FrameOutcome& outcome) override {
    const std::vector<uint8_t> diagnostics =
        outcome.diagnostics ? encodeDiagnostics(*outcome.diagnostics) : std::vector<uint8_t>{};
    const auto ack = simstream::encodeAck({static_cast<uint32_t>(frame.seq), outcome.serial_bytes_written,
                                           static_cast<uint32_t>(diagnostics.size())});
    std::vector<uint8_t> reply(ack.begin(), ack.end());
    reply.insert(reply.end(), diagnostics.begin(), diagnostics.end());
    size_t done = 0;
    while (done < reply.size()) {
      const ssize_t n = ::send(fd_, reply.data() + done, reply.size() - done, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        spdlog::warn("camera {}: cannot send ack: {}", name(), std::strerror(errno));
        return;
      }
      done += static_cast<size_t>(n);
    }
  }

 private:
  bool tryConnect(std::string& error) {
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

  // False when the simulator closed the socket (an error mid-frame is logged as such).
  bool readExact(uint8_t* out, size_t size, bool at_frame_start) {
    size_t done = 0;
    while (done < size) {
      const ssize_t n = ::read(fd_, out + done, size - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        if (n < 0) spdlog::warn("camera {}: read error: {}", name(), std::strerror(errno));
        if (!at_frame_start || done > 0)
          spdlog::warn("camera {}: stream ended inside a frame", name());
        else
          spdlog::info("camera {}: the simulator closed the stream", name());
        return false;
      }
      done += static_cast<size_t>(n);
    }
    return true;
  }

  std::string path_;
  int fd_ = -1;
};

}  // namespace

TRACKER_REGISTER_CAMERA(sim, "sim:SOCKET         the simulator's frame stream (Unix socket, lockstep)",
                        [](const std::string& target, const CameraOptions&) {
                          return std::make_unique<SimCamera>(target);
                        });

}  // namespace tracker::drivers
