// The simulator's camera frame stream (`--camera sim:PATH`), shared by both ends.
// PATH is a Unix-domain stream socket on which the simulator listens; armor_tracker connects.
//   simulator -> tracker, per frame: SimFrameHeader (32 bytes) then width*height*3 bytes BGR,
//                                    row-major, top row first.
//   tracker -> simulator, after handling that frame: SimFrameAck (16 bytes). Every AimCommand
//                                    it counts was written to serial and tcdrain'ed first.
// Header byte layout (offsets): magic u32 @0, version u16 @4, reserved u16 @6 (0), seq u32 @8,
// width u32 @12, height u32 @16, serial_bytes u32 @20, stamp_ns i64 @24 -- the natural layout
// of the C struct. Ack: magic u32 @0, seq u32 @4, commands_sent u32 @8, reserved u32 @12 (0).
// All fields little-endian. Plain C++/POSIX: the simulator includes this header as is.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace tracker::simstream {

inline constexpr uint32_t kFrameMagic = 0x464D4941;  // "AIMF" as little-endian bytes
inline constexpr uint32_t kAckMagic = 0x4B4D4941;    // "AIMK"
inline constexpr uint16_t kVersion = 1;
inline constexpr size_t kHeaderSize = 32;
inline constexpr size_t kAckSize = 16;
// Larger frames are refused as corrupt headers (no camera we target comes near it).
inline constexpr uint32_t kMaxDimension = 8192;

struct SimFrameHeader {
  uint32_t seq = 0;
  uint32_t width = 0;
  uint32_t height = 0;
  int64_t stamp_ns = 0;  // capture (mid-exposure) time, host clock
  // Serial bytes the simulator wrote to the tracker before this frame, mod 2^32 (0: not
  // counted); the tracker decodes exactly that many first (lockstep).
  uint32_t serial_bytes = 0;

  size_t imageBytes() const { return static_cast<size_t>(width) * height * 3; }
};

struct SimFrameAck {
  uint32_t seq = 0;
  uint32_t commands_sent = 0;  // AimCommand frames written (and drained) for this frame: 0 or 1
};

namespace detail {
inline void putLe(uint8_t* out, uint64_t value, size_t bytes) {
  for (size_t i = 0; i < bytes; ++i) out[i] = static_cast<uint8_t>(value >> (8 * i));
}
inline uint64_t getLe(const uint8_t* in, size_t bytes) {
  uint64_t v = 0;
  for (size_t i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(in[i]) << (8 * i);
  return v;
}
}  // namespace detail

inline std::array<uint8_t, kHeaderSize> encodeHeader(const SimFrameHeader& h) {
  std::array<uint8_t, kHeaderSize> out{};
  detail::putLe(&out[0], kFrameMagic, 4);
  detail::putLe(&out[4], kVersion, 2);
  detail::putLe(&out[6], 0, 2);  // reserved
  detail::putLe(&out[8], h.seq, 4);
  detail::putLe(&out[12], h.width, 4);
  detail::putLe(&out[16], h.height, 4);
  detail::putLe(&out[20], h.serial_bytes, 4);
  detail::putLe(&out[24], static_cast<uint64_t>(h.stamp_ns), 8);
  return out;
}

// nullopt unless magic, version and reserved fields match and 0 < width, height <=
// kMaxDimension.
inline std::optional<SimFrameHeader> decodeHeader(const uint8_t* in) {
  if (detail::getLe(&in[0], 4) != kFrameMagic || detail::getLe(&in[4], 2) != kVersion ||
      detail::getLe(&in[6], 2) != 0)
    return std::nullopt;
  SimFrameHeader h;
  h.seq = static_cast<uint32_t>(detail::getLe(&in[8], 4));
  h.width = static_cast<uint32_t>(detail::getLe(&in[12], 4));
  h.height = static_cast<uint32_t>(detail::getLe(&in[16], 4));
  h.stamp_ns = static_cast<int64_t>(detail::getLe(&in[24], 8));
  h.serial_bytes = static_cast<uint32_t>(detail::getLe(&in[20], 4));
  if (h.width == 0 || h.height == 0 || h.width > kMaxDimension || h.height > kMaxDimension)
    return std::nullopt;
  return h;
}

inline std::array<uint8_t, kAckSize> encodeAck(const SimFrameAck& a) {
  std::array<uint8_t, kAckSize> out{};
  detail::putLe(&out[0], kAckMagic, 4);
  detail::putLe(&out[4], a.seq, 4);
  detail::putLe(&out[8], a.commands_sent, 4);
  detail::putLe(&out[12], 0, 4);  // reserved
  return out;
}

// nullopt unless magic matches, the reserved word is 0 and commands_sent <= 1.
inline std::optional<SimFrameAck> decodeAck(const uint8_t* in) {
  if (detail::getLe(&in[0], 4) != kAckMagic || detail::getLe(&in[12], 4) != 0) return std::nullopt;
  SimFrameAck a;
  a.seq = static_cast<uint32_t>(detail::getLe(&in[4], 4));
  a.commands_sent = static_cast<uint32_t>(detail::getLe(&in[8], 4));
  if (a.commands_sent > 1) return std::nullopt;
  return a;
}

}  // namespace tracker::simstream
