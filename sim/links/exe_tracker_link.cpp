#include "sim/links/exe_tracker_link.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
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
using Clock = std::chrono::steady_clock;

std::string errnoText(const std::string& what) { return what + ": " + std::strerror(errno); }

// The last lines of the tracker's log, for failure messages.
std::string logTail(const std::string& path, int lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) all.push_back(line);
  std::string out;
  for (std::size_t i = all.size() > static_cast<std::size_t>(lines) ? all.size() - lines : 0;
       i < all.size(); ++i)
    out += "\n  | " + all[i];
  return out;
}

class ExeTracker : public SerialTrackerLink {
 public:
  ExeTracker(const ExeLinkOptions& options, const Scenario& scenario, uint64_t seed)
      : SerialTrackerLink(scenario, seed), opt_(options) {
    log_path_ = opt_.work_dir + "/tracker.log";
    config_path_ = opt_.work_dir + "/tracker_config.yaml";
    // The destructor does not run when the constructor throws: clean up here too.
    try {
      writeConfig();
      makeSocketDir();
      openPty();
      listenSocket();
      spawn();
      acceptTracker();
      start(opt_.our_color);
    } catch (...) {
      failed_ = true;
      shutdown();
      throw;
    }
  }

  ~ExeTracker() override { shutdown(); }

 private:
  void toTracker(const std::vector<uint8_t>& bytes, int64_t host_ns) override {
    checkStop();
    writeAll(master_, bytes, "serial");
    arrivals_.push_back({serial_bytes_, host_ns});
  }

  FrameReply exchangeFrame(const cv::Mat& frame, int64_t stamp_host_ns,
                           int64_t host_now_ns) override {
    checkStop();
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
    if (ack.seq != header.seq)
      fail("tracker acked frame " + std::to_string(ack.seq) + ", expected " +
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

  // A private folder (0700) for the socket, removed with its contents at the end.
  void makeSocketDir() {
    const char* tmp = std::getenv("TMPDIR");
    const std::string base = tmp != nullptr && *tmp != '\0' ? tmp : "/tmp";
    std::string path = base + "/aimloop-" + std::to_string(::getpid()) + "-XXXXXX";
    if (::mkdtemp(path.data()) == nullptr)
      throw std::runtime_error(errnoText("cannot create a folder in " + base));
    socket_dir_ = path;
    socket_path_ = socket_dir_ + "/frames.sock";
    if (socket_path_.size() >= sizeof(sockaddr_un::sun_path))
      throw std::runtime_error("frame stream socket path too long (TMPDIR): " + socket_path_);
  }

  void openPty() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0)
      throw std::runtime_error(errnoText("pty"));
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
    listen_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, socket_path_.c_str(), sizeof(addr.sun_path) - 1);
    if (listen_ < 0 || ::bind(listen_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
        ::listen(listen_, 1) != 0)
      throw std::runtime_error(errnoText("frame stream socket " + socket_path_));
  }

  void spawn() {
    const std::vector<std::string> args = {opt_.executable, "--camera",    "sim:" + socket_path_,
                                           "--serial",      slave_path_,   "--config",
                                           config_path_,    "--log-level", "info"};
    ChildOptions child;
    child.argv = args;
    child.output_path = log_path_;
    try {
      child_ = ChildProcess(child);
    } catch (const ChildExecError& e) {
      throw std::runtime_error(std::string("tracker link: ") + e.what());
    }
  }

  Clock::time_point deadline() const {
    const std::chrono::duration<double> timeout(opt_.timeout_s);
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout);
  }

  std::string seconds() const {
    char text[32];
    std::snprintf(text, sizeof text, "%g s", opt_.timeout_s);
    return text;
  }

  // Waits until `fd` is ready for `events` (POLLIN or POLLOUT), polling in 100 ms steps until
  // `until`; fails the run when the tracker dies, aimloop is told to stop, or time runs out.
  void waitReady(int fd, short events, Clock::time_point until,
                 const std::string& timeout_problem) {
    for (;;) {
      checkStop();
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
      if (left <= 0) break;
      pollfd p{fd, events, 0};
      const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 100)));
      if (r > 0) return;  // ready, or an error or hang-up the read or write reports
      if (r < 0 && errno != EINTR) fail(errnoText("poll"));
      checkAlive();
    }
    fail(timeout_problem);
  }

  void waitReadable(int fd, const char* what, Clock::time_point until) {
    waitReady(fd, POLLIN, until,
              std::string("no ") + what + " from the tracker within " + seconds());
  }

  void acceptTracker() {
    const Clock::time_point until = deadline();
    while (socket_ < 0) {
      waitReadable(listen_, "connection", until);
      socket_ = ::accept4(listen_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
      if (socket_ < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR &&
          errno != ECONNABORTED)
        fail(errnoText("accept"));
    }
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

  // Everything the tracker wrote to serial until its running count reached `total`, and not a
  // byte more: bytes written after the ack stay in the pty for the next frame's count.
  std::vector<uint8_t> readSerialUpTo(uint32_t total) {
    const uint32_t missing = total - serial_received_;  // mod 2^32
    if (missing > (1u << 30))
      fail("frame " + std::to_string(frame_seq_) + "'s ack counts " + std::to_string(total) +
           " serial bytes in all, fewer than the " + std::to_string(serial_received_) +
           " already read");
    std::vector<uint8_t> bytes;
    const Clock::time_point until = deadline();
    while (serial_received_ != total) {
      uint8_t buf[512];
      const size_t want = std::min<size_t>(sizeof(buf), total - serial_received_);
      const ssize_t n = ::read(master_, buf, want);
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
        waitReadable(master_, "serial bytes", until);
        continue;
      }
      if (n <= 0) fail(errnoText("serial read"));
      bytes.insert(bytes.end(), buf, buf + n);
      serial_received_ += static_cast<uint32_t>(n);
    }
    return bytes;
  }

  void readAll(int fd, uint8_t* out, size_t size, const char* what) {
    size_t got = 0;
    const Clock::time_point until = deadline();
    while (got < size) {
      const ssize_t n = ::read(fd, out + got, size - got);
      if (n == 0) fail(std::string("tracker closed the stream while sending its ") + what);
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
        waitReadable(fd, what, until);
        continue;
      }
      if (n < 0) fail(errnoText(what));
      got += static_cast<size_t>(n);
    }
  }

  void writeAll(int fd, const std::vector<uint8_t>& bytes, const char* what) {
    writeAll(fd, bytes.data(), bytes.size(), what);
  }

  void writeAll(int fd, const uint8_t* data, size_t size, const char* what) {
    if (fd == master_) serial_bytes_ += static_cast<uint32_t>(size);
    size_t sent = 0;
    const Clock::time_point until = deadline();
    while (sent < size) {
      // Non-blocking: a tracker that stops reading fails the run instead of blocking it.
      const ssize_t n = fd == socket_ ? ::send(fd, data + sent, size - sent, MSG_NOSIGNAL)
                                      : ::write(fd, data + sent, size - sent);
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
        waitReady(fd, POLLOUT, until,
                  std::string("the tracker stopped reading its ") + what + ": not done within " +
                      seconds());
        continue;
      }
      if (n < 0) fail(errnoText(what));
      sent += static_cast<size_t>(n);
    }
  }

  void checkAlive() {
    if (exit_reported_) return;
    const std::optional<ExitStatus> status = child_.poll();
    if (!status) return;
    exit_reported_ = true;
    failed_ = true;
    std::ostringstream why;
    if (status->exited) why << "exited with status " << status->code;
    if (status->signal != 0) why << "was killed by signal " << status->signal;
    throw std::runtime_error("tracker " + opt_.executable + " " + why.str() +
                             "; its last log lines:" + logTail(log_path_, 8));
  }

  // SIGINT or SIGTERM to aimloop: give up, the destructor ends the tracker.
  void checkStop() {
    const int sig = stopSignal();
    if (sig == 0) return;
    failed_ = true;
    throw std::runtime_error(std::string("tracker link: stopped by ") +
                             (sig == SIGINT ? "SIGINT" : "SIGTERM"));
  }

  [[noreturn]] void fail(const std::string& problem) {
    failed_ = true;
    // A closed stream (EOF, EPIPE) is usually a tracker that is exiting: report its status.
    if (!exit_reported_) child_.waitFor(std::chrono::milliseconds(200));
    checkAlive();
    throw std::runtime_error("tracker link: " + problem +
                             "; last tracker log lines:" + logTail(log_path_, 8));
  }

  // Whatever way the run ends: the tracker's whole group ended, every fd closed, the socket
  // folder removed. Never throws (it runs during unwinding).
  void shutdown() noexcept {
    const bool failing = failed_ || std::uncaught_exceptions() > 0;
    if (socket_ >= 0) ::close(socket_);
    if (listen_ >= 0) ::close(listen_);
    socket_ = listen_ = -1;
    if (!socket_dir_.empty()) {
      std::error_code ec;
      std::filesystem::remove_all(socket_dir_, ec);
    }
    // Closing the stream ends a healthy tracker; give it a moment, then insist (its whole group:
    // SIGTERM, SIGKILL after 1 s). One that failed the run gets no moment.
    if (child_.started() && (failing || !child_.waitFor(std::chrono::seconds(1))))
      child_.terminate();
    if (slave_ >= 0) ::close(slave_);
    if (master_ >= 0) ::close(master_);
    slave_ = master_ = -1;
  }

  ExeLinkOptions opt_;
  std::string log_path_, config_path_, socket_dir_, socket_path_, slave_path_;
  int master_ = -1, slave_ = -1, listen_ = -1, socket_ = -1;
  ChildProcess child_;
  bool exit_reported_ = false;
  bool failed_ = false;  // the run failed: end the tracker at once
  uint8_t seq_ = 0;
  uint32_t frame_seq_ = 0;
  uint32_t serial_bytes_ = 0;                    // written to the pty, mod 2^32
  uint32_t serial_received_ = 0;                 // read from it, mod 2^32
  std::vector<stream::SerialArrival> arrivals_;  // since the last frame
};

}  // namespace

std::unique_ptr<TrackerLink> makeExeTrackerLink(const ExeLinkOptions& options,
                                                const Scenario& scenario, uint64_t seed) {
  return std::make_unique<ExeTracker>(options, scenario, seed);
}

}  // namespace sim
