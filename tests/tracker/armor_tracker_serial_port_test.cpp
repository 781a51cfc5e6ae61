// SerialPort against a pseudo-terminal pair: raw byte round trips both ways, and reopening
// after the peer went away (the way a USB-UART disappears and comes back).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

#include "tracker/drivers/camera_driver.hpp"
#include "tracker/drivers/serial_port.hpp"

using tracker::drivers::SerialPort;
using tracker::drivers::SerialPortOptions;

namespace {

struct Pty {
  int master = -1, slave = -1;
  std::string name;
  Pty() {
    char buf[256];
    if (::openpty(&master, &slave, buf, nullptr, nullptr) != 0)
      throw std::runtime_error("openpty failed");
    name = buf;
    termios tio{};
    ::tcgetattr(slave, &tio);
    ::cfmakeraw(&tio);  // before the port opens: no echo, no CR/LF translation
    ::tcsetattr(slave, TCSANOW, &tio);
  }
  ~Pty() { close(); }
  void close() {
    if (master >= 0) ::close(master);
    if (slave >= 0) ::close(slave);
    master = slave = -1;
  }
};

std::vector<uint8_t> allByteValues() {
  std::vector<uint8_t> v(256);
  for (int i = 0; i < 256; ++i) v[i] = static_cast<uint8_t>(i);
  return v;
}

// Reads from the port until `count` bytes came or 2 s passed (a guard, not a measurement).
std::vector<uint8_t> readFromPort(SerialPort& port, size_t count) {
  std::vector<uint8_t> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    pollfd p{port.fd(), POLLIN, 0};
    ::poll(&p, 1, 50);
    if (!port.readAvailable(got)) break;
  }
  return got;
}

std::vector<uint8_t> readFromFd(int fd, size_t count) {
  std::vector<uint8_t> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    uint8_t buf[512];
    const ssize_t n = ::read(fd, buf, sizeof(buf));
    if (n <= 0) break;
    got.insert(got.end(), buf, buf + n);
  }
  return got;
}

void roundTrip(SerialPort& port, int master) {
  const std::vector<uint8_t> bytes = allByteValues();
  ASSERT_EQ(::write(master, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  EXPECT_EQ(readFromPort(port, bytes.size()), bytes);
  ASSERT_TRUE(port.writeAll(bytes.data(), bytes.size()));
  EXPECT_EQ(readFromFd(master, bytes.size()), bytes);
}

}  // namespace

TEST(SerialPort, RawRoundTripOverPty) {
  Pty pty;
  SerialPort port(pty.name, SerialPortOptions{921600, 0.5});
  ASSERT_TRUE(port.ensureOpen());
  roundTrip(port, pty.master);
}

TEST(SerialPort, ReopensAfterThePeerCloses) {
  // A stable path (like a udev symlink) that points at whichever pty is current.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("serial_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path link = dir / "tty";
  auto pty = std::make_unique<Pty>();
  std::filesystem::create_symlink(pty->name, link);

  SerialPort port(link.string(), SerialPortOptions{921600, 0.05});
  ASSERT_TRUE(port.ensureOpen());
  roundTrip(port, pty->master);

  pty.reset();  // the device went away: the port must notice and close
  std::vector<uint8_t> ignored;
  for (int i = 0; i < 40 && port.isOpen(); ++i) {
    pollfd p{port.fd(), POLLIN, 0};
    ::poll(&p, 1, 50);
    port.readAvailable(ignored);
  }
  EXPECT_FALSE(port.isOpen());

  pty = std::make_unique<Pty>();  // it came back, under the same stable name
  const std::filesystem::path tmp = dir / "tty.new";
  std::filesystem::create_symlink(pty->name, tmp);
  std::filesystem::rename(tmp, link);
  for (int i = 0; i < 100 && !port.ensureOpen(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(port.isOpen());
  roundTrip(port, pty->master);
  std::filesystem::remove_all(dir);
}

TEST(SerialPort, MissingDeviceIsNotAnError) {
  SerialPort port("/nonexistent/ttyUSB9");
  EXPECT_FALSE(port.ensureOpen());
  EXPECT_FALSE(port.isOpen());
  std::vector<uint8_t> out;
  EXPECT_FALSE(port.readAvailable(out));
}

TEST(SerialPort, UnsupportedBaudIsRejected) {
  EXPECT_THROW(SerialPort("/dev/null", SerialPortOptions{123456, 0.5}),
               tracker::drivers::DriverError);
}

TEST(SerialPort, NotATtyDoesNotOpen) {
  SerialPort port("/dev/null");
  EXPECT_FALSE(port.ensureOpen());
}
