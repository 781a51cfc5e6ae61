#include <fcntl.h>
#include <poll.h>
#include <spdlog/spdlog.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tracker/drivers/camera_driver.hpp"
#include "tracker/drivers/serial_port.hpp"

namespace tracker::drivers {

namespace {

speed_t termiosSpeed(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 576000:
      return B576000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 1152000:
      return B1152000;
    case 1500000:
      return B1500000;
    case 2000000:
      return B2000000;
    case 3000000:
      return B3000000;
    case 4000000:
      return B4000000;
    default:
      throw DriverError(
          "serial baud rate " + std::to_string(baud) +
          " is not supported (use 115200, 460800, 921600, 1000000, 2000000, 4000000, ...)");
  }
}

}  // namespace

SerialPort::SerialPort(std::string path, const SerialPortOptions& options)
    : path_(std::move(path)), options_(options), speed_(termiosSpeed(options.baud)) {}

SerialPort::~SerialPort() { close(); }

bool SerialPort::ensureOpen() {
  if (fd_ >= 0) return true;
  const auto now = std::chrono::steady_clock::now();
  if (tried_ && now - last_try_ < std::chrono::duration<double>(options_.retry_interval_s))
    return false;
  tried_ = true;
  last_try_ = now;
  std::string error;
  if (tryOpen(error)) {
    spdlog::info("serial {}: open at {} baud", path_, options_.baud);
    failure_logged_ = false;
    return true;
  }
  if (!failure_logged_) {
    spdlog::warn("serial {}: cannot open ({}); retrying every {} s", path_, error,
                 options_.retry_interval_s);
    failure_logged_ = true;
  }
  return false;
}

bool SerialPort::tryOpen(std::string& error) {
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = std::strerror(errno);
    return false;
  }
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    error = std::string("not a tty: ") + std::strerror(errno);
    ::close(fd);
    return false;
  }
  ::cfmakeraw(&tio);  // 8 data bits, no parity, no echo, no line editing
  tio.c_cflag &= ~(CSTOPB | CRTSCTS | PARENB);
  tio.c_cflag |= CLOCAL | CREAD | CS8;
  tio.c_iflag &= ~(IXON | IXOFF | IXANY);
  // VMIN 1 with O_NONBLOCK: "no data" is EAGAIN, so a read of 0 can only mean hang-up.
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed_);
  ::cfsetospeed(&tio, speed_);
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    error = std::string("cannot configure: ") + std::strerror(errno);
    ::close(fd);
    return false;
  }
  fd_ = fd;
  return true;
}

bool SerialPort::readAvailable(std::vector<uint8_t>& out) {
  if (fd_ < 0) return false;
  uint8_t chunk[4096];
  while (true) {
    const ssize_t n = ::read(fd_, chunk, sizeof(chunk));
    if (n > 0) {
      out.insert(out.end(), chunk, chunk + n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
    // 0 on a non-blocking tty means hang-up (the peer or the USB device went away).
    closeWithReason(n == 0 ? "hang-up" : std::string("read error: ") + std::strerror(errno));
    return false;
  }
}

bool SerialPort::writeAll(const uint8_t* data, size_t size, int timeout_ms) {
  if (fd_ < 0) return false;
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, timeout_ms) > 0 && !(p.revents & (POLLERR | POLLHUP))) continue;
      closeWithReason("write timed out");
      return false;
    }
    closeWithReason(std::string("write error: ") + std::strerror(errno));
    return false;
  }
  while (::tcdrain(fd_) != 0) {
    if (errno == EINTR) continue;
    closeWithReason(std::string("tcdrain failed: ") + std::strerror(errno));
    return false;
  }
  return true;
}

void SerialPort::closeWithReason(const std::string& reason) {
  spdlog::warn("serial {}: closed ({}); reopening every {} s", path_, reason,
               options_.retry_interval_s);
  failure_logged_ = true;  // the retry's failures are the same state: log them no more
  last_try_ = std::chrono::steady_clock::now();
  close();
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

}  // namespace tracker::drivers
