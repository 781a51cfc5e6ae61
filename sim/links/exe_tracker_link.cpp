#include "sim/links/exe_tracker_link.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <termios.h>
#include <unistd.h>

#include "sim/links/serial_tracker_link.hpp"
#include "sim/process/child_process.hpp"
#include "tracker/simlink/diagnostics_wire.hpp"
#include "tracker/simlink/sim_frame_stream.hpp"

namespace sim {

namespace {

namespace stream = tracker::simstream;

std::string errnoText(const std::string& what) { return what + ": " + std::strerror(errno); }

// The last lines of the tracker's log, for failure messages.
std::string logTail(const std::string& path, int lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) all.push_back(line);
  std::string out;
  for (std::size_t i = all.size() > static_cast<std::size_t>(lines) ? all.size() - lines : 0; i < all.size(); ++i)
    out += "\n  | " + all[i];
  return out;
}

class ExeTracker : public SerialTrackerLink {
 public:
  ExeTracker(const ExeLinkOptions& options, const Scenario& scenario, uint64_t seed)
      : SerialTrackerLink(scenario, seed), opt_(options) {
    log_path_ = opt_.work_dir + "/tracker.log";
    config_path_ = opt_.work_dir + "/tracker_config.yaml";
    socket_path_ = "/tmp/aimloop-" + std::to_string(::getpid()) + "-" + std::to_string(++instances_) + ".sock";
    writeConfig();
    openPty();
    listenSocket();
    spawn();
    acceptTracker();
    start(opt_.our_color);
  }

  ~ExeTracker() override { shutdown(); }

 private:
  void toTracker(const std::vector<uint8_t>& bytes, int64_t host_ns) override {
    writeAll(master_, bytes, "serial");
    arrivals_.push_back({serial_bytes_, host_ns});
  }

  FrameReply exchangeFrame(const cv::Mat& frame, int64_t stamp_host_ns, int64_t host_now_ns) override {
    stream::SimFrameHeader header;
    header.seq = ++frame_seq_;
    header.width = static_cast<uint32_t>(frame.cols);
    header.height = static_cast<uint32_t>(frame.rows);
    header.stamp_ns = stamp_host_ns;
    header.host_now_ns = host_now_ns;
    header.serial_bytes = serial_bytes_;
    writeAll(socket_, stream::encodeFramePrefix(header, arrivals_), "frame stream");
    arrivals_.clear();
    const cv::Mat continuous = frame.isContinuous() ? frame : frame.clone();
    writeAll(socket_, continuous.data, continuous.total() * continuous.elemSize(), "frame stream");

    const stream::SimFrameAck ack = readAck();
    if (ack.seq != header.seq) fail("tracker acked frame " + std::to_string(ack.seq) + ", expected " +
                                    std::to_string(header.seq));
    FrameReply reply;
    if (ack.diagnostics_bytes > 0) reply.diagnostics = readDiagnostics(ack.diagnostics_bytes);
    reply.serial = readSerialUpTo(ack.serial_bytes);
    return reply;
  }

  void writeConfig() {
    std::ofstream out(config_path_);
    YAML::Emitter emitter;
    emitter.SetDoublePrecision(17);
    emitter << opt_.config;
    out << emitter.c_str() << "\n";
    if (!out) throw std::runtime_error("cannot write " + config_path_);
  }

  void openPty() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) throw std::runtime_error(errnoText("pty"));
    slave_path_ = ::ptsname(master_);
    // Raw before the tracker opens it, so nothing we write is echoed or translated.
    slave_ = ::open(slave_path_.c_str(), O_RDWR | O_NOCTTY);
    if (slave_ < 0) throw std::runtime_error(errnoText("open " + slave_path_));
    termios tio{};
    ::tcgetattr(slave_, &tio);
    ::cfmakeraw(&tio);
    ::tcsetattr(slave_, TCSANOW, &tio);
  }

  void listenSocket() {
    listen_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, socket_path_.c_str(), sizeof(addr.sun_path) - 1);
    ::unlink(socket_path_.c_str());
    if (listen_ < 0 || ::bind(listen_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
        ::listen(listen_, 1) != 0)
      throw std::runtime_error(errnoText("frame stream socket " + socket_path_));
  }

  void spawn() {
    const std::vector<std::string> args = {opt_.executable, "--camera", "sim:" + socket_path_, "--serial",
                                           slave_path_,     "--config", config_path_,           "--log-level",
                                           "info"};
    ChildOptions child;
    child.argv = args;
    child.output_path = log_path_;
    try {
      child_ = ChildProcess(child);
    } catch (const ChildExecError& e) {
      throw std::runtime_error(std::string("tracker link: ") + e.what());
    }
  }

  // Waits for `fd` to become readable; fails the run when the tracker dies or stays silent.
  void waitReadable(int fd, const char* what) {
    const int step_ms = 100;
    for (int waited = 0; waited < opt_.timeout_s * 1000; waited += step_ms) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, step_ms) > 0) return;
      checkAlive();
    }
    fail(std::string("no ") + what + " from the tracker within " + std::to_string(opt_.timeout_s) + " s");
  }

  void acceptTracker() {
    waitReadable(listen_, "connection");
    socket_ = ::accept4(listen_, nullptr, nullptr, SOCK_CLOEXEC);
    if (socket_ < 0) fail(errnoText("accept"));
  }

  stream::SimFrameAck readAck() {
    uint8_t buf[stream::kAckSize];
    readAll(socket_, buf, sizeof(buf), "frame ack");
    const auto ack = stream::decodeAck(buf);
    if (!ack) fail("malformed frame ack");
    return *ack;
  }

  tracker::FrameDiagnostics readDiagnostics(uint32_t size) {
    std::vector<uint8_t> bytes(size);
    readAll(socket_, bytes.data(), bytes.size(), "frame diagnostics");
    try {
      return tracker::drivers::decodeDiagnostics(bytes.data(), bytes.size());
    } catch (const tracker::drivers::DiagnosticsDecodeError& e) {
      fail(std::string("frame ") + std::to_string(frame_seq_) + ": " + e.what());
    }
  }

  // Everything the tracker wrote to serial until its running count reached `total`.
  std::vector<uint8_t> readSerialUpTo(uint32_t total) {
    std::vector<uint8_t> bytes;
    while (serial_received_ != total) {
      waitReadable(master_, "serial bytes");
      uint8_t buf[512];
      const ssize_t n = ::read(master_, buf, sizeof(buf));
      if (n <= 0) fail(errnoText("serial read"));
      bytes.insert(bytes.end(), buf, buf + n);
      serial_received_ += static_cast<uint32_t>(n);
    }
    return bytes;
  }

  void readAll(int fd, uint8_t* out, size_t size, const char* what) {
    size_t got = 0;
    while (got < size) {
      waitReadable(fd, what);
      const ssize_t n = ::read(fd, out + got, size - got);
      if (n == 0) fail(std::string("tracker closed the stream while sending its ") + what);
      if (n < 0 && errno != EINTR) fail(errnoText(what));
      if (n > 0) got += static_cast<size_t>(n);
    }
  }

  void writeAll(int fd, const std::vector<uint8_t>& bytes, const char* what) {
    writeAll(fd, bytes.data(), bytes.size(), what);
  }

  void writeAll(int fd, const uint8_t* data, size_t size, const char* what) {
    if (fd == master_) serial_bytes_ += static_cast<uint32_t>(size);
    size_t sent = 0;
    while (sent < size) {
      const ssize_t n = ::send(fd, data + sent, size - sent, MSG_NOSIGNAL);
      if (n < 0 && errno == ENOTSOCK) {
        const ssize_t w = ::write(fd, data + sent, size - sent);
        if (w < 0 && errno != EINTR) fail(errnoText(what));
        if (w > 0) sent += static_cast<size_t>(w);
        continue;
      }
      if (n < 0 && errno != EINTR) fail(errnoText(what));
      if (n > 0) sent += static_cast<size_t>(n);
    }
  }

  void checkAlive() {
    if (exit_reported_) return;
    const std::optional<ExitStatus> status = child_.poll();
    if (!status) return;
    exit_reported_ = true;
    std::ostringstream why;
    if (status->exited) why << "exited with status " << status->code;
    if (status->signal != 0) why << "was killed by signal " << status->signal;
    throw std::runtime_error("tracker " + opt_.executable + " " + why.str() + "; its last log lines:" +
                             logTail(log_path_, 8));
  }

  [[noreturn]] void fail(const std::string& problem) {
    checkAlive();
    throw std::runtime_error("tracker link: " + problem + "; last tracker log lines:" + logTail(log_path_, 8));
  }

  void shutdown() {
    if (socket_ >= 0) ::close(socket_);
    if (listen_ >= 0) ::close(listen_);
    ::unlink(socket_path_.c_str());
    // Closing the stream ends the tracker; give it a moment, then insist (its whole group).
    if (child_.started() && !child_.waitFor(std::chrono::seconds(1))) child_.terminate();
    if (slave_ >= 0) ::close(slave_);
    if (master_ >= 0) ::close(master_);
  }

  ExeLinkOptions opt_;
  std::string log_path_, config_path_, socket_path_, slave_path_;
  int master_ = -1, slave_ = -1, listen_ = -1, socket_ = -1;
  ChildProcess child_;
  bool exit_reported_ = false;
  uint8_t seq_ = 0;
  uint32_t frame_seq_ = 0;
  uint32_t serial_bytes_ = 0;     // written to the pty, mod 2^32
  uint32_t serial_received_ = 0;  // read from it, mod 2^32
  std::vector<stream::SerialArrival> arrivals_;  // since the last frame
  static inline int instances_ = 0;
};

}  // namespace

std::unique_ptr<TrackerLink> makeExeTrackerLink(const ExeLinkOptions& options, const Scenario& scenario,
                                                uint64_t seed) {
  return std::make_unique<ExeTracker>(options, scenario, seed);
}

}  // namespace sim
