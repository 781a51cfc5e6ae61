#include <cstring>
#include <sstream>

#include "tracker/drivers/camera_driver.hpp"
#include "tracker/drivers/serial_log.hpp"
#include "tracker/protocol/byte_io.hpp"

namespace tracker::drivers {

namespace {

constexpr uint32_t kMaxRecordBytes = 1u << 24;  // a larger length means a corrupt log
constexpr size_t kRecordHeaderBytes = 12;       // host_t_ns i64, size u32

}  // namespace

SerialLogWriter::SerialLogWriter(const std::string& path)
    : path_(path),
      bytes_(path, std::ios::binary | std::ios::trunc),
      frames_(path + ".frames", std::ios::trunc) {
  if (!bytes_ || !frames_) throw DriverError("--record " + path + ": cannot create the log files");
  bytes_.write(kSerialLogMagic, sizeof(kSerialLogMagic));
}

void SerialLogWriter::writeBytes(int64_t host_t_ns, const uint8_t* data, size_t size) {
  protocol::ByteWriter head(kRecordHeaderBytes);
  head.i64(host_t_ns);
  head.u32(static_cast<uint32_t>(size));
  bytes_.write(reinterpret_cast<const char*>(head.written().data()), kRecordHeaderBytes);
  bytes_.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  bytes_.flush();  // a crash or power cut keeps everything up to the last read
}

void SerialLogWriter::writeFrame(const FrameLogEntry& e) {
  frames_ << e.seq << ' ' << e.stamp_ns << ' ' << e.handled_ns << '\n';
  frames_.flush();
}

SerialLogReader::SerialLogReader(const std::string& path)
    : path_(path), in_(path, std::ios::binary) {
  char magic[sizeof(kSerialLogMagic)] = {};
  if (!in_) throw DriverError("--replay " + path + ": cannot open the log");
  if (!in_.read(magic, sizeof(magic)) || std::memcmp(magic, kSerialLogMagic, sizeof(magic)) != 0)
    throw DriverError("--replay " + path + ": not a serial log (missing the AIMSLOG1 magic)");
  std::ifstream frames(path + ".frames");
  std::string line;
  for (int line_no = 1; std::getline(frames, line); ++line_no) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    FrameLogEntry e;
    if (!(fields >> e.seq >> e.stamp_ns >> e.handled_ns))
      throw DriverError("--replay " + path + ".frames line " + std::to_string(line_no) +
                        ": expected 'seq stamp_ns handled_ns'");
    frames_.push_back(e);
  }
}

bool SerialLogReader::next(SerialLogRecord& record) {
  uint8_t head[kRecordHeaderBytes];
  in_.read(reinterpret_cast<char*>(head), sizeof(head));
  if (in_.gcount() == 0) return false;
  if (in_.gcount() != sizeof(head))
    throw DriverError("--replay " + path_ + ": truncated record header");
  protocol::ByteReader fields(head, sizeof(head));
  record.host_t_ns = fields.i64();
  const uint32_t size = fields.u32();
  if (size > kMaxRecordBytes) throw DriverError("--replay " + path_ + ": corrupt record length");
  record.bytes.resize(size);
  in_.read(reinterpret_cast<char*>(record.bytes.data()), size);
  if (static_cast<uint32_t>(in_.gcount()) != size)
    throw DriverError("--replay " + path_ + ": truncated record");
  return true;
}

}  // namespace tracker::drivers
