// The simulator's camera frame stream (`--camera sim:PATH`), shared by both ends.
// PATH is a Unix-domain stream socket on which the simulator listens; armor_tracker connects.
// The simulator runs in lockstep on simulated time, so it also plays the host's clock: each
// frame says what time it is on the (simulated) host clock and when every serial chunk
// since the previous frame arrived on it.
//   simulator -> tracker, per frame: SimFrameHeader (48 bytes), `arrivals` SerialArrival
//                records (16 bytes each), then width*height*3 bytes BGR, row-major, top row
//                first.
//   tracker -> simulator, after handling that frame: SimFrameAck (16 bytes), then
//                `diagnostics_bytes` of the tracker's diagnostics for the frame
//                (diagnostics_wire.hpp; 0 bytes when the frame was not processed). Every
//                serial byte it counts was written and tcdrain'ed first.
// Header byte layout (offsets): magic u32 @0, version u16 @4, reserved u16 @6 (0), seq u32 @8,
// width u32 @12, height u32 @16, serial_bytes u32 @20, stamp_ns i64 @24, host_now_ns i64 @32,
// arrivals u32 @40, reserved u32 @44 (0). Arrival: bytes_end u32 @0, reserved u32 @4 (0),
// host_ns i64 @8. Ack: magic u32 @0, seq u32 @4, serial_bytes u32 @8, diagnostics_bytes u32
// @12. All fields little-endian. Plain C++: the simulator includes this header as is.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace tracker::simstream {

inline constexpr uint32_t kFrameMagic = 0x464D4941;  // "AIMF" as little-endian bytes
inline constexpr uint32_t kAckMagic = 0x4B4D4941;    // "AIMK"
inline constexpr uint16_t kVersion = 2;
inline constexpr size_t kHeaderSize = 48;
inline constexpr size_t kArrivalSize = 16;
inline constexpr size_t kAckSize = 16;
// Larger values are refused as corrupt (no camera or frame period comes near them).
inline constexpr uint32_t kMaxDimension = 8192;
inline constexpr uint32_t kMaxArrivals = 100000;
inline constexpr uint32_t kMaxDiagnosticsBytes = 1u << 24;

struct SimFrameHeader {
  uint32_t seq = 0;
  uint32_t width = 0;
  uint32_t height = 0;
  int64_t stamp_ns = 0;     // capture (mid-exposure) time, host clock
  int64_t host_now_ns = 0;  // delivery time, host clock: "now" while the tracker handles it
  // Serial bytes the simulator wrote to the tracker before this frame, mod 2^32; the tracker
  // decodes exactly that many first (lockstep).
  uint32_t serial_bytes = 0;
  uint32_t arrivals = 0;  // SerialArrival records that follow the header

  size_t imageBytes() const { return static_cast<size_t>(width) * height * 3; }
};

// The serial bytes up to bytes_end (running count, mod 2^32) reached the host at host_ns.
struct SerialArrival {
  uint32_t bytes_end = 0;
  int64_t host_ns = 0;
};

struct SimFrameAck {
  uint32_t seq = 0;
  uint32_t serial_bytes = 0;  // written by the tracker since it started, mod 2^32
  uint32_t diagnostics_bytes = 0;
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
  detail::putLe(&out[8], h.seq, 4);
  detail::putLe(&out[12], h.width, 4);
  detail::putLe(&out[16], h.height, 4);
  detail::putLe(&out[20], h.serial_bytes, 4);
  detail::putLe(&out[24], static_cast<uint64_t>(h.stamp_ns), 8);
  detail::putLe(&out[32], static_cast<uint64_t>(h.host_now_ns), 8);
  detail::putLe(&out[40], h.arrivals, 4);
  return out;  // the reserved fields stay 0
}

// nullopt unless magic, version and reserved fields match, 0 < width, height <=
// kMaxDimension and arrivals <= kMaxArrivals.
inline std::optional<SimFrameHeader> decodeHeader(const uint8_t* in) {
  if (detail::getLe(&in[0], 4) != kFrameMagic || detail::getLe(&in[4], 2) != kVersion ||
      detail::getLe(&in[6], 2) != 0 || detail::getLe(&in[44], 4) != 0)
    return std::nullopt;
  SimFrameHeader h;
  h.seq = static_cast<uint32_t>(detail::getLe(&in[8], 4));
  h.width = static_cast<uint32_t>(detail::getLe(&in[12], 4));
  h.height = static_cast<uint32_t>(detail::getLe(&in[16], 4));
  h.serial_bytes = static_cast<uint32_t>(detail::getLe(&in[20], 4));
  h.stamp_ns = static_cast<int64_t>(detail::getLe(&in[24], 8));
  h.host_now_ns = static_cast<int64_t>(detail::getLe(&in[32], 8));
  h.arrivals = static_cast<uint32_t>(detail::getLe(&in[40], 4));
  if (h.width == 0 || h.height == 0 || h.width > kMaxDimension || h.height > kMaxDimension ||
      h.arrivals > kMaxArrivals)
    return std::nullopt;
  return h;
}

inline std::array<uint8_t, kArrivalSize> encodeArrival(const SerialArrival& a) {
  std::array<uint8_t, kArrivalSize> out{};
  detail::putLe(&out[0], a.bytes_end, 4);
  detail::putLe(&out[8], static_cast<uint64_t>(a.host_ns), 8);
  return out;
}

// nullopt unless the reserved word is 0.
inline std::optional<SerialArrival> decodeArrival(const uint8_t* in) {
  if (detail::getLe(&in[4], 4) != 0) return std::nullopt;
  return SerialArrival{static_cast<uint32_t>(detail::getLe(&in[0], 4)),
                       static_cast<int64_t>(detail::getLe(&in[8], 8))};
}

// Everything a frame sends before its pixels: the header (with `arrivals` set from the
// records) and the arrival records.
inline std::vector<uint8_t> encodeFramePrefix(SimFrameHeader header, const std::vector<SerialArrival>& arrivals) {
  header.arrivals = static_cast<uint32_t>(arrivals.size());
  const auto head = encodeHeader(header);
  std::vector<uint8_t> out(head.begin(), head.end());
  for (const SerialArrival& a : arrivals) {
    const auto record = encodeArrival(a);
    out.insert(out.end(), record.begin(), record.end());
  }
  return out;
}

inline std::array<uint8_t, kAckSize> encodeAck(const SimFrameAck& a) {
  std::array<uint8_t, kAckSize> out{};
  detail::putLe(&out[0], kAckMagic, 4);
  detail::putLe(&out[4], a.seq, 4);
  detail::putLe(&out[8], a.serial_bytes, 4);
  detail::putLe(&out[12], a.diagnostics_bytes, 4);
  return out;
}

// nullopt unless magic matches and diagnostics_bytes <= kMaxDiagnosticsBytes.
inline std::optional<SimFrameAck> decodeAck(const uint8_t* in) {
  if (detail::getLe(&in[0], 4) != kAckMagic) return std::nullopt;
  SimFrameAck a;
  a.seq = static_cast<uint32_t>(detail::getLe(&in[4], 4));
  a.serial_bytes = static_cast<uint32_t>(detail::getLe(&in[8], 4));
  a.diagnostics_bytes = static_cast<uint32_t>(detail::getLe(&in[12], 4));
  if (a.diagnostics_bytes > kMaxDiagnosticsBytes) return std::nullopt;
  return a;
}

}  // namespace tracker::simstream
