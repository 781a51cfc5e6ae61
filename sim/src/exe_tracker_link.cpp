#include "sim/exe_tracker_link.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include "sim/wire_round_trip.hpp"
#include "tracker/drivers/sim_frame_stream.hpp"
#include "tracker/protocol/conversions.hpp"
#include "tracker/protocol/frame_codec.hpp"
#include "tracker/protocol/messages.hpp"

namespace sim {

namespace {

namespace proto = tracker::protocol;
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

class ExeTracker : public TrackerLink {
 public:
  explicit ExeTracker(const ExeLinkOptions& options) : opt_(options) {
    log_path_ = opt_.work_dir + "/tracker.log";
    config_path_ = opt_.work_dir + "/tracker_config.yaml";
    socket_path_ = "/tmp/aimloop-" + std::to_string(::getpid()) + "-" + std::to_string(++instances_) + ".sock";
    writeConfig();
    openPty();
    listenSocket();
    spawn();
    acceptTracker();
    sendStatus();
  }

  ~ExeTracker() override { shutdown(); }

  void onImu(const tracker::ImuSample& sample) override {
    writeAll(master_, proto::encode(toImuSampleMessage(sample), seq_++), "serial");
  }

  std::optional<tracker::AimCommand> onFrame(const cv::Mat& frame, int64_t t_capture_ns, int64_t) override {
    stream::SimFrameHeader header;
    header.seq = ++frame_seq_;
    header.width = static_cast<uint32_t>(frame.cols);
    header.height = static_cast<uint32_t>(frame.rows);
    header.stamp_ns = t_capture_ns;
    // Never 0 (which means "not counted"): the status message always precedes frames.
    header.serial_bytes = serial_bytes_;
    const auto bytes = stream::encodeHeader(header);
    writeAll(socket_, std::vector<uint8_t>(bytes.begin(), bytes.end()), "frame stream");
    const cv::Mat continuous = frame.isContinuous() ? frame : frame.clone();
    writeAll(socket_, continuous.data, continuous.total() * continuous.elemSize(), "frame stream");

    const stream::SimFrameAck ack = readAck();
    if (ack.seq != header.seq) fail("tracker acked frame " + std::to_string(ack.seq) + ", expected " +
                                    std::to_string(header.seq));
    if (ack.commands_sent == 0) return std::nullopt;
    return readCommand();
  }

  const tracker::FrameDiagnostics* diagnostics() const override { return nullptr; }

 private:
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
                                           slave_path_,     "--config", config_path_,           "--frame-clock",
                                           "mcu",           "--log-level", "info"};
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error(errnoText("fork"));
    if (pid_ == 0) {
      const int log = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (log >= 0) {
        ::dup2(log, STDOUT_FILENO);
        ::dup2(log, STDERR_FILENO);
      }
      std::vector<char*> argv;
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      std::fprintf(stderr, "cannot execute %s: %s\n", argv[0], std::strerror(errno));
      ::_exit(127);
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

  void sendStatus() {
    proto::StatusMessage status;
    status.our_color = opt_.our_color == tracker::Color::Red ? proto::TeamColor::Red : proto::TeamColor::Blue;
    status.mode = proto::RobotMode::AutoAim;
    writeAll(master_, proto::encode(status, seq_++), "serial");
  }

  stream::SimFrameAck readAck() {
    uint8_t buf[stream::kAckSize];
    readAll(socket_, buf, sizeof(buf), "frame ack");
    const auto ack = stream::decodeAck(buf);
    if (!ack) fail("malformed frame ack");
    return *ack;
  }

  tracker::AimCommand readCommand() {
    for (;;) {
      while (auto frame = decoder_.pop()) {
        if (auto m = proto::parseAimCommand(*frame)) return fromWire(*m);
      }
      waitReadable(master_, "aim command");
      uint8_t buf[512];
      const ssize_t n = ::read(master_, buf, sizeof(buf));
      if (n <= 0) fail(errnoText("serial read"));
      decoder_.push(buf, static_cast<size_t>(n));
    }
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
    int status = 0;
    if (pid_ <= 0 || ::waitpid(pid_, &status, WNOHANG) != pid_) return;
    pid_ = -1;
    std::ostringstream why;
    if (WIFEXITED(status)) why << "exited with status " << WEXITSTATUS(status);
    if (WIFSIGNALED(status)) why << "was killed by signal " << WTERMSIG(status);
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
    if (pid_ > 0) {
      // Closing the stream ends the tracker; give it a moment, then insist.
      for (int i = 0; i < 50 && ::waitpid(pid_, nullptr, WNOHANG) == 0; ++i) ::usleep(20000);
      if (::waitpid(pid_, nullptr, WNOHANG) == 0) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
      }
    }
    if (slave_ >= 0) ::close(slave_);
    if (master_ >= 0) ::close(master_);
  }

  ExeLinkOptions opt_;
  std::string log_path_, config_path_, socket_path_, slave_path_;
  int master_ = -1, slave_ = -1, listen_ = -1, socket_ = -1;
  pid_t pid_ = -1;
  uint8_t seq_ = 0;
  uint32_t frame_seq_ = 0;
  uint32_t serial_bytes_ = 0;  // written to the pty, mod 2^32
  proto::FrameDecoder decoder_;
  static inline int instances_ = 0;
};

}  // namespace

std::unique_ptr<TrackerLink> makeExeTrackerLink(const ExeLinkOptions& options) {
  return std::make_unique<ExeTracker>(options);
}

}  // namespace sim
