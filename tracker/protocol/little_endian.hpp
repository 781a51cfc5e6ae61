// Little-endian field access for the wire protocol, independent of the host's byte order.
// Private to tracker/src: the public headers speak in whole frames and messages.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace tracker::protocol::detail {

static_assert(std::numeric_limits<float>::is_iec559, "the wire carries IEEE-754 binary32 floats");

inline void putU8(std::vector<uint8_t>& out, uint8_t value) { out.push_back(value); }

inline void putU16(std::vector<uint8_t>& out, uint16_t value) {
  out.push_back(static_cast<uint8_t>(value & 0xFFu));
  out.push_back(static_cast<uint8_t>(value >> 8));
}

inline void putU32(std::vector<uint8_t>& out, uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<uint8_t>(value >> shift));
}

inline void putI64(std::vector<uint8_t>& out, int64_t value) {
  const auto bits = static_cast<uint64_t>(value);
  for (int shift = 0; shift < 64; shift += 8) out.push_back(static_cast<uint8_t>(bits >> shift));
}

inline void putF32(std::vector<uint8_t>& out, float value) {
  uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  putU32(out, bits);
}

inline uint16_t readU16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (static_cast<unsigned>(p[1]) << 8));
}

// Reads fields in order from a payload whose size the caller has already checked.
class LittleEndianReader {
 public:
  explicit LittleEndianReader(const uint8_t* data) : p_(data) {}

  uint8_t u8() { return *p_++; }

  uint32_t u32() {
    uint32_t value = 0;
    for (int shift = 0; shift < 32; shift += 8) value |= static_cast<uint32_t>(*p_++) << shift;
    return value;
  }

  int64_t i64() {
    uint64_t bits = 0;
    for (int shift = 0; shift < 64; shift += 8) bits |= static_cast<uint64_t>(*p_++) << shift;
    return static_cast<int64_t>(bits);
  }

  float f32() {
    const uint32_t bits = u32();
    float value = 0;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }

 private:
  const uint8_t* p_;
};

}  // namespace tracker::protocol::detail
