// CRC8 and CRC16 of the DJI referee-system serial framing (tracker/PROTOCOL.md).
// CRC8: reflected polynomial 0x31 (table value 0x8C), init 0xFF, no final xor.
// CRC16: reflected CCITT polynomial 0x1021 (table value 0x8408), init 0xFFFF, no final xor.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace tracker::protocol {

inline constexpr uint8_t kCrc8Init = 0xFF;
inline constexpr uint16_t kCrc16Init = 0xFFFF;

// Continues a running CRC: pass the previous result as `crc` to checksum data in pieces.
uint8_t crc8(const uint8_t* data, size_t size, uint8_t crc = kCrc8Init);
uint16_t crc16(const uint8_t* data, size_t size, uint16_t crc = kCrc16Init);

// The lookup tables, exposed so tests and the MCU side can compare them entry by entry.
const std::array<uint8_t, 256>& crc8Table();
const std::array<uint16_t, 256>& crc16Table();

}  // namespace tracker::protocol
