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
// @12. All fields little-endian (protocol/byte_io.hpp). Plain C++: the simulator includes this
// header as is.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "tracker/protocol/byte_io.hpp"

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
// The bytes written, as the fixed-size record they must add up to.
template <size_t N>
std::array<uint8_t, N> record(const protocol::ByteWriter& w) {
  if (w.size() != N) throw std::logic_error("sim frame stream: a record of the wrong size");
  std::array<uint8_t, N> out{};
  std::copy(w.written().begin(), w.written().end(), out.begin());
  return out;
}
}  // namespace detail

inline std::array<uint8_t, kHeaderSize> encodeHeader(const SimFrameHeader& h) {
  protocol::ByteWriter w(kHeaderSize);
  w.u32(kFrameMagic);
  w.u16(kVersion);
  w.zeros(2);
  w.u32(h.seq);
  w.u32(h.width);
  w.u32(h.height);
  w.u32(h.serial_bytes);
  w.i64(h.stamp_ns);
  w.i64(h.host_now_ns);
  w.u32(h.arrivals);
  w.zeros(4);
  return detail::record<kHeaderSize>(w);
}

// nullopt unless magic, version and reserved fields match, 0 < width, height <=
// kMaxDimension and arrivals <= kMaxArrivals.
inline std::optional<SimFrameHeader> decodeHeader(const uint8_t* in) {
  protocol::ByteReader r(in, kHeaderSize);
  const uint32_t magic = r.u32();
  const uint16_t version = r.u16();
  const uint16_t reserved = r.u16();
  SimFrameHeader h;
  h.seq = r.u32();
  h.width = r.u32();
  h.height = r.u32();
  h.serial_bytes = r.u32();
  h.stamp_ns = r.i64();
  h.host_now_ns = r.i64();
  h.arrivals = r.u32();
  if (magic != kFrameMagic || version != kVersion || reserved != 0 || r.u32() != 0)
    return std::nullopt;
  if (h.width == 0 || h.height == 0 || h.width > kMaxDimension || h.height > kMaxDimension ||
      h.arrivals > kMaxArrivals)
    return std::nullopt;
  return h;
}

inline std::array<uint8_t, kArrivalSize> encodeArrival(const SerialArrival& a) {
  protocol::ByteWriter w(kArrivalSize);
  w.u32(a.bytes_end);
  w.zeros(4);
  w.i64(a.host_ns);
  return detail::record<kArrivalSize>(w);
}

// nullopt unless the reserved word is 0.
inline std::optional<SerialArrival> decodeArrival(const uint8_t* in) {
  protocol::ByteReader r(in, kArrivalSize);
  SerialArrival a;
  a.bytes_end = r.u32();
  if (r.u32() != 0) return std::nullopt;
  a.host_ns = r.i64();
  return a;
}

// Everything a frame sends before its pixels: the header (with `arrivals` set from the
// records) and the arrival records.
inline std::vector<uint8_t> encodeFramePrefix(SimFrameHeader header,
                                              const std::vector<SerialArrival>& arrivals) {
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
  protocol::ByteWriter w(kAckSize);
  w.u32(kAckMagic);
  w.u32(a.seq);
  w.u32(a.serial_bytes);
  w.u32(a.diagnostics_bytes);
  return detail::record<kAckSize>(w);
}

// nullopt unless magic matches and diagnostics_bytes <= kMaxDiagnosticsBytes.
inline std::optional<SimFrameAck> decodeAck(const uint8_t* in) {
  protocol::ByteReader r(in, kAckSize);
  if (r.u32() != kAckMagic) return std::nullopt;
  SimFrameAck a;
  a.seq = r.u32();
  a.serial_bytes = r.u32();
  a.diagnostics_bytes = r.u32();
  if (a.diagnostics_bytes > kMaxDiagnosticsBytes) return std::nullopt;
  return a;
}

}  // namespace tracker::simstream
