#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "tracker/protocol/byte_io.hpp"
#include "tracker/protocol/crc.hpp"
#include "tracker/protocol/frame_codec.hpp"

namespace tracker::protocol {
namespace {

constexpr size_t kHeaderCrcCoverage = kHeaderSize - 1;  // SOF, data_length, seq
// Input is copied into the working buffer this much at a time, so a huge push never
// makes the decoder hold more than one frame plus this.
constexpr size_t kPushSliceSize = 1024;

// The u16 at `offset` of the `available` bytes at `start` (the callers checked the size).
uint16_t u16At(const uint8_t* start, size_t available, size_t offset) {
  ByteReader in(start, available);
  in.skip(offset);
  return in.u16();
}

}  // namespace

bool operator==(const Frame& a, const Frame& b) {
  return a.cmd_id == b.cmd_id && a.seq == b.seq && a.payload == b.payload;
}

std::vector<uint8_t> encodeFrame(uint16_t cmd_id, uint8_t seq, const uint8_t* payload,
                                 size_t size) {
  if (size > kMaxWirePayload) {
    throw std::length_error("protocol: payload of " + std::to_string(size) +
                            " bytes exceeds the frame limit of " + std::to_string(kMaxWirePayload));
  }
  ByteWriter frame(size + kFrameOverhead);
  frame.u8(kStartOfFrame);
  frame.u16(static_cast<uint16_t>(size));
  frame.u8(seq);
  frame.u8(crc8(frame.written().data(), kHeaderCrcCoverage));
  frame.u16(cmd_id);
  frame.bytes(payload, size);
  frame.u16(crc16(frame.written().data(), frame.size()));
  return frame.take();
}

std::vector<uint8_t> encodeFrame(uint16_t cmd_id, uint8_t seq,
                                 const std::vector<uint8_t>& payload) {
  return encodeFrame(cmd_id, seq, payload.data(), payload.size());
}

FrameDecoder::FrameDecoder(size_t max_payload) : max_payload_(max_payload) {
  if (max_payload > kMaxWirePayload) {
    throw std::invalid_argument("protocol: FrameDecoder max_payload " +
                                std::to_string(max_payload) + " exceeds the frame limit of " +
                                std::to_string(kMaxWirePayload));
  }
  buffer_.reserve(max_payload_ + kFrameOverhead + kPushSliceSize);
}

void FrameDecoder::push(const uint8_t* data, size_t size) {
  if (data == nullptr) return;
  counters_.bytes_received += size;
  while (size > 0) {
    const size_t slice = std::min(size, kPushSliceSize);
    buffer_.insert(buffer_.end(), data, data + slice);
    data += slice;
    size -= slice;
    decodeBuffer();
  }
}

std::optional<Frame> FrameDecoder::pop() {
  if (ready_.empty()) return std::nullopt;
  Frame frame = std::move(ready_.front());
  ready_.pop_front();
  return frame;
}

void FrameDecoder::decodeBuffer() {
  size_t pos = 0;
  while (pos < buffer_.size()) {
    const size_t consumed = decodeAt(pos);
    if (consumed == 0) break;
    pos += consumed;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(pos));
}

size_t FrameDecoder::decodeAt(size_t pos) {
  const uint8_t* start = buffer_.data() + pos;
  const size_t available = buffer_.size() - pos;

  if (*start != kStartOfFrame) {
    const void* sof = std::memchr(start, kStartOfFrame, available);
    const size_t skipped =
        sof ? static_cast<size_t>(static_cast<const uint8_t*>(sof) - start) : available;
    counters_.garbage_bytes += skipped;
    return skipped;
  }
  if (available < kHeaderSize) return 0;
  // A rejected SOF gives up only that byte: a real frame may begin inside the false one.
  if (crc8(start, kHeaderCrcCoverage) != start[kHeaderCrcCoverage]) {
    ++counters_.crc8_failures;
    ++counters_.garbage_bytes;
    return 1;
  }
  const size_t payload_size = u16At(start, available, 1);
  if (payload_size > max_payload_) {
    ++counters_.oversize_lengths;
    ++counters_.garbage_bytes;
    return 1;
  }
  const size_t frame_size = payload_size + kFrameOverhead;
  if (available < frame_size) return 0;
  const size_t crc_offset = frame_size - kCrc16Size;
  if (crc16(start, crc_offset) != u16At(start, available, crc_offset)) {
    ++counters_.crc16_failures;
    ++counters_.garbage_bytes;
    return 1;
  }
  accept(pos, frame_size);
  return frame_size;
}

void FrameDecoder::accept(size_t pos, size_t frame_size) {
  const uint8_t* start = buffer_.data() + pos;
  Frame frame;
  frame.seq = start[3];
  frame.cmd_id = u16At(start, frame_size, kHeaderSize);
  const uint8_t* payload = start + kHeaderSize + kCmdIdSize;
  frame.payload.assign(payload, payload + (frame_size - kFrameOverhead));

  if (last_seq_) counters_.frames_missed_by_seq += static_cast<uint8_t>(frame.seq - *last_seq_ - 1);
  last_seq_ = frame.seq;
  ++counters_.frames_ok;
  ready_.push_back(std::move(frame));
}

}  // namespace tracker::protocol
