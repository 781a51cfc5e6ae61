// The serial byte log of `--record LOG` / `--replay LOG` (docs/deploy.md):
//   file  = magic "AIMSLOG1" (8 bytes), then records until the end of the file
//   record = host_t_ns i64 | length u32 | length bytes    (little-endian; host_t_ns is the
//            host monotonic time the bytes were read from the port)
// Beside it, LOG.frames (text) lists every frame handled: "seq stamp_ns handled_ns" per line,
// host clock, so a replay puts each frame at the same place among the serial bytes.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace tracker::drivers {

inline constexpr char kSerialLogMagic[8] = {'A', 'I', 'M', 'S', 'L', 'O', 'G', '1'};

struct SerialLogRecord {
  int64_t host_t_ns = 0;
  std::vector<uint8_t> bytes;
};

struct FrameLogEntry {
  uint64_t seq = 0;
  int64_t stamp_ns = 0;    // capture, host clock
  int64_t handled_ns = 0;  // host time the tracker got the frame
};

class SerialLogWriter {
 public:
  // Throws DriverError when the files cannot be created.
  explicit SerialLogWriter(const std::string& path);
  void writeBytes(int64_t host_t_ns, const uint8_t* data, size_t size);
  void writeFrame(const FrameLogEntry& entry);

 private:
  std::string path_;
  std::ofstream bytes_, frames_;
};

class SerialLogReader {
 public:
  // Throws DriverError when the file is missing or lacks the magic.
  explicit SerialLogReader(const std::string& path);
  // False at the clean end of the file; throws DriverError on a truncated record.
  bool next(SerialLogRecord& record);
  // The LOG.frames entries (empty when that file does not exist).
  const std::vector<FrameLogEntry>& frames() const { return frames_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::vector<FrameLogEntry> frames_;
};

}  // namespace tracker::drivers
