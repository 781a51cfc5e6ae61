// Table-driven CRCs; the tables are generated at compile time from the reflected polynomials.
#include "tracker/protocol/crc.hpp"

namespace tracker::protocol {
namespace {

constexpr uint8_t kCrc8ReflectedPoly = 0x8C;      // 0x31 bit-reversed
constexpr uint16_t kCrc16ReflectedPoly = 0x8408;  // 0x1021 bit-reversed

// Entry i is the CRC register after shifting the byte i through it LSB first.
template <typename Register>
constexpr std::array<Register, 256> makeReflectedTable(Register reflected_poly) {
  std::array<Register, 256> table{};
  for (unsigned i = 0; i < 256; ++i) {
    Register reg = static_cast<Register>(i);
    for (int bit = 0; bit < 8; ++bit) {
      const bool lsb_set = (reg & 1u) != 0;
      reg = static_cast<Register>(reg >> 1);
      if (lsb_set) reg = static_cast<Register>(reg ^ reflected_poly);
    }
    table[i] = reg;
  }
  return table;
}

constexpr std::array<uint8_t, 256> kCrc8Table = makeReflectedTable<uint8_t>(kCrc8ReflectedPoly);
constexpr std::array<uint16_t, 256> kCrc16Table = makeReflectedTable<uint16_t>(kCrc16ReflectedPoly);

// The referee-system table starts 0x00, 0x5e, 0xbc, 0xe2 (CRC8) and 0x0000, 0x1189 (CRC16).
static_assert(kCrc8Table[1] == 0x5E && kCrc8Table[2] == 0xBC && kCrc8Table[3] == 0xE2);
static_assert(kCrc16Table[1] == 0x1189 && kCrc16Table[255] == 0x0F78);

}  // namespace

uint8_t crc8(const uint8_t* data, size_t size, uint8_t crc) {
  for (size_t i = 0; i < size; ++i) crc = kCrc8Table[crc ^ data[i]];
  return crc;
}

uint16_t crc16(const uint8_t* data, size_t size, uint16_t crc) {
  for (size_t i = 0; i < size; ++i) {
    crc = static_cast<uint16_t>((crc >> 8) ^ kCrc16Table[(crc ^ data[i]) & 0xFFu]);
  }
  return crc;
}

const std::array<uint8_t, 256>& crc8Table() { return kCrc8Table; }
const std::array<uint16_t, 256>& crc16Table() { return kCrc16Table; }

}  // namespace tracker::protocol
