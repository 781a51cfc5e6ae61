// Referee-system style serial framing (tracker/PROTOCOL.md):
//   SOF 0xA5 | data_length u16 | seq u8 | CRC8(header) | cmd_id u16 | data | CRC16(frame)
// all little-endian. CRC8 covers the first 4 bytes; CRC16 covers everything before it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace tracker::protocol {

inline constexpr uint8_t kStartOfFrame = 0xA5;
inline constexpr size_t kHeaderSize = 5;  // SOF, data_length, seq, CRC8
inline constexpr size_t kCmdIdSize = 2;
inline constexpr size_t kCrc16Size = 2;
inline constexpr size_t kFrameOverhead = kHeaderSize + kCmdIdSize + kCrc16Size;
inline constexpr size_t kMaxWirePayload = 0xFFFF;  // what data_length can express
// The decoder's default cap: a corrupt length beyond it is rejected at once instead of
// making the decoder wait for (and buffer) up to 64 KiB.
inline constexpr size_t kDefaultMaxPayload = 512;

struct Frame {
  uint16_t cmd_id = 0;
  uint8_t seq = 0;
  std::vector<uint8_t> payload;

  size_t wireSize() const { return payload.size() + kFrameOverhead; }
};
bool operator==(const Frame& a, const Frame& b);
inline bool operator!=(const Frame& a, const Frame& b) { return !(a == b); }

// Throws std::length_error when size > kMaxWirePayload.
std::vector<uint8_t> encodeFrame(uint16_t cmd_id, uint8_t seq, const uint8_t* payload, size_t size);
std::vector<uint8_t> encodeFrame(uint16_t cmd_id, uint8_t seq, const std::vector<uint8_t>& payload);

// Every byte pushed ends up in exactly one of: an accepted frame, garbage_bytes, or the
// decoder's buffer (bufferedBytes()), so bytes_received = sum(frame wire sizes) +
// garbage_bytes + bufferedBytes().
struct DecoderCounters {
  uint64_t bytes_received = 0;
  uint64_t frames_ok = 0;
  uint64_t crc8_failures = 0;     // a SOF byte followed by a header that fails its CRC8
  uint64_t crc16_failures = 0;    // a valid header whose frame fails its CRC16
  uint64_t oversize_lengths = 0;  // a valid header announcing more than max_payload bytes
  uint64_t garbage_bytes = 0;     // bytes discarded while searching for a frame
  // Frames the sender numbered but we never accepted, from gaps in seq (mod 256, so an
  // outage of 256 frames or more is under-counted).
  uint64_t frames_missed_by_seq = 0;
};

// Streaming decoder: feed it whatever chunks the serial port returns, take frames out.
// On a bad header or CRC it drops one byte and searches for the next SOF, so a frame that
// starts inside a corrupt or truncated one is still found. Memory stays bounded by
// max_payload plus a small working chunk, however large the pushes are.
class FrameDecoder {
 public:
  // Throws std::invalid_argument when max_payload > kMaxWirePayload.
  explicit FrameDecoder(size_t max_payload = kDefaultMaxPayload);

  void push(const uint8_t* data, size_t size);
  void push(const std::vector<uint8_t>& bytes) { push(bytes.data(), bytes.size()); }

  // Oldest decoded frame not yet taken, or nullopt. Frames queue until taken.
  std::optional<Frame> pop();
  size_t framesReady() const { return ready_.size(); }

  // Bytes held back because they may be the start of a frame still arriving.
  size_t bufferedBytes() const { return buffer_.size(); }
  const DecoderCounters& counters() const { return counters_; }
  size_t maxPayload() const { return max_payload_; }

 private:
  // Decodes what it can from buffer_ and drops the consumed prefix.
  void decodeBuffer();
  // Returns the number of bytes consumed at `pos`, or 0 when more bytes are needed.
  size_t decodeAt(size_t pos);
  void accept(size_t pos, size_t frame_size);

  size_t max_payload_;
  std::vector<uint8_t> buffer_;
  std::deque<Frame> ready_;
  DecoderCounters counters_;
  std::optional<uint8_t> last_seq_;
};

}  // namespace tracker::protocol
