// The MCU's serial link: a tty in raw 8N1 mode (a USB-UART on the robot, a pty in the
// simulator). It survives unplugging: on a read/write error or hang-up it closes, and
// ensureOpen() retries opening every retry_interval_s, logging once per state change.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace tracker::drivers {

struct SerialPortOptions {
  int baud = 921600;
  double retry_interval_s = 0.5;
};

class SerialPort {
 public:
  // Throws DriverError for a baud rate termios does not offer.
  SerialPort(std::string path, const SerialPortOptions& options = {});
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Opens the port when it is closed and the retry interval since the last try has passed
  // (the first call tries at once). Returns isOpen().
  bool ensureOpen();
  bool isOpen() const { return fd_ >= 0; }
  int fd() const { return fd_; }  // -1 while closed; for poll()
  const std::string& path() const { return path_; }

  // Appends every byte readable right now, without blocking. On an error or hang-up it
  // closes the port and returns false.
  bool readAvailable(std::vector<uint8_t>& out);
  // Writes all bytes (waiting up to timeout_ms for buffer space) and tcdrain()s them.
  // On failure it closes the port and returns false.
  bool writeAll(const uint8_t* data, size_t size, int timeout_ms = 100);
  void close();

 private:
  bool tryOpen(std::string& error);
  void closeWithReason(const std::string& reason);

  std::string path_;
  SerialPortOptions options_;
  unsigned speed_;  // termios speed_t
  int fd_ = -1;
  bool tried_ = false;
  bool failure_logged_ = false;
  std::chrono::steady_clock::time_point last_try_{};
};

}  // namespace tracker::drivers
