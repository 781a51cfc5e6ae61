// `--camera sim:SOCKET`: the simulator as armor_tracker's event source. Frames come over a
// Unix-domain stream socket (sim_frame_stream.hpp), the MCU's bytes over the pty given as
// --serial. The simulator runs in lockstep on simulated time and plays the host's clock:
// each frame says what time it is and when every serial chunk since the previous frame
// arrived, so the source hands the port's bytes on only with the frames, at those times,
// and answers each frame with the lockstep ack (the bytes written so far, and the frame's
// diagnostics). Registered as the `sim` scheme (source_registry.hpp).
#pragma once

#include <array>
#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tracker/drivers/event_source.hpp"
#include "tracker/drivers/serial_port.hpp"
#include "tracker/drivers/source_registry.hpp"
#include "tracker/simlink/sim_frame_stream.hpp"

namespace tracker::drivers {

class SimSource : public EventSource {
 public:
  // Throws DriverError for a socket path too long or an unusable serial setting.
  SimSource(std::string socket_path, const SourceOptions& options);
  ~SimSource() override;

  // Connects, retrying for a few seconds while the simulator starts.
  void open(const std::atomic<bool>& stop) override;
  // Reads the stream without blocking for more than 100 ms (Idle meanwhile, also inside a
  // frame). A complete frame gives, in order: the bytes the simulator wrote before it, one
  // Serial event per arrival record at its time (the rest at the frame's "now"), a Tick and
  // the Frame at "now".
  SourceEvent next() override;
  bool write(const uint8_t* data, size_t size) override;
  // Sends the ack (and the diagnostics) for the frame just handled.
  void frameDone(const FrameOutcome& outcome) override;
  std::string description() const override;

 private:
  // What has come of the frame being read.
  enum class Stage { Header, Arrivals, Image, Serial };

  bool tryConnect(std::string& error);
  int serialFd() const { return serial_ && serial_->isOpen() ? serial_->fd() : -1; }
  void pullSerial();
  // Reads what the socket has (no blocking) into the current stage; false at end of stream.
  bool readStream();
  // Moves to the next stage when the current one is complete.
  void advance();
  // Waits (up to 100 ms per call, 5 s per frame) for the serial bytes the header announced;
  // true when they are all here or the wait is over.
  bool serialComplete();
  void emitFrame();
  void deliver(size_t count, int64_t host_ns);
  SourceEvent end(bool failed, const std::string& message);

  std::string path_;
  int fd_ = -1;
  std::unique_ptr<SerialPort> serial_;

  Stage stage_ = Stage::Header;
  std::vector<uint8_t> buffer_;  // header, then arrival records
  size_t got_ = 0;               // bytes of the current stage read so far
  simstream::SimFrameHeader header_;
  std::vector<simstream::SerialArrival> arrivals_;
  CameraFrame frame_;
  std::chrono::steady_clock::time_point serial_deadline_;

  std::vector<uint8_t> unread_;          // read from the port, not yet handed on
  uint32_t serial_bytes_read_ = 0;       // since start, mod 2^32
  uint32_t serial_bytes_delivered_ = 0;  // of those, handed on
  std::deque<SourceEvent> pending_;
};

}  // namespace tracker::drivers
