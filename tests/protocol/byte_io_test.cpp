// The one little-endian writer/reader: exact bytes for every field type, and reads past the
// end refused with the offset where the data ran out.
#include "tracker/protocol/byte_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace tracker::protocol {
namespace {

using Bytes = std::vector<uint8_t>;

TEST(ByteIo, WritesEveryFieldLittleEndian) {
  ByteWriter w;
  w.u8(0xA1);
  w.u16(0x0102);
  w.u32(0x03040506);
  w.i32(-2);
  w.u64(0x0708090A0B0C0D0Eull);
  w.i64(-1'700'000'000'000'000'000);
  w.f32(1.0f);  // 0x3F800000
  w.f64(-2.5);  // 0xC004000000000000
  w.zeros(2);
  const uint8_t tail[] = {0xEE, 0xFF};
  w.bytes(tail, sizeof tail);
  const Bytes expected = {0xA1,                                            // u8
                          0x02, 0x01,                                      // u16
                          0x06, 0x05, 0x04, 0x03,                          // u32
                          0xFE, 0xFF, 0xFF, 0xFF,                          // i32 -2
                          0x0E, 0x0D, 0x0C, 0x0B, 0x0A, 0x09, 0x08, 0x07,  // u64
                          0x00, 0x00, 0xD6, 0xC9, 0x01, 0x63, 0x68, 0xE8,  // i64 -1.7e18
                          0x00, 0x00, 0x80, 0x3F,                          // f32 1.0
                          0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x04, 0xC0,  // f64 -2.5
                          0x00, 0x00, 0xEE, 0xFF};
  EXPECT_EQ(w.size(), expected.size());
  EXPECT_EQ(w.take(), expected);
}

TEST(ByteIo, ReadsBackWhatWasWritten) {
  ByteWriter w;
  w.u8(200);
  w.u16(65535);
  w.u32(4'000'000'000u);
  w.i32(std::numeric_limits<int32_t>::min());
  w.u64(std::numeric_limits<uint64_t>::max());
  w.i64(std::numeric_limits<int64_t>::min());
  w.f32(-0.0f);
  w.f64(std::numeric_limits<double>::denorm_min());
  w.f32(std::numeric_limits<float>::quiet_NaN());
  const Bytes bytes = w.take();
  ByteReader r(bytes);
  EXPECT_EQ(r.u8(), 200);
  EXPECT_EQ(r.u16(), 65535);
  EXPECT_EQ(r.u32(), 4'000'000'000u);
  EXPECT_EQ(r.i32(), std::numeric_limits<int32_t>::min());
  EXPECT_EQ(r.u64(), std::numeric_limits<uint64_t>::max());
  EXPECT_EQ(r.i64(), std::numeric_limits<int64_t>::min());
  const float negative_zero = r.f32();
  EXPECT_EQ(negative_zero, 0.0f);
  EXPECT_TRUE(std::signbit(negative_zero));
  EXPECT_EQ(r.f64(), std::numeric_limits<double>::denorm_min());
  EXPECT_TRUE(std::isnan(r.f32()));
  EXPECT_EQ(r.pos(), bytes.size());
  EXPECT_EQ(r.remaining(), 0u);
}

TEST(ByteIo, ReadingPastTheEndNamesTheOffset) {
  const Bytes bytes = {1, 2, 3, 4, 5, 6};
  ByteReader r(bytes);
  EXPECT_EQ(r.u32(), 0x04030201u);
  try {
    r.u32();
    FAIL() << "read 4 bytes out of 2";
  } catch (const ByteReadError& e) {
    EXPECT_EQ(e.offset(), 4u);
    EXPECT_EQ(e.wanted(), 4u);
    EXPECT_EQ(e.size(), 6u);
    EXPECT_STREQ(e.what(), "byte 4: expected 4 more bytes, the data ends (6 bytes)");
  }
  // A failed read consumes nothing.
  EXPECT_EQ(r.pos(), 4u);
  EXPECT_EQ(r.u16(), 0x0605);
  EXPECT_THROW(r.u8(), ByteReadError);
  EXPECT_THROW(ByteReader(bytes).skip(7), ByteReadError);
  EXPECT_THROW(ByteReader(nullptr, 0).u8(), ByteReadError);
}

TEST(ByteIo, ReaderSeesOnlyTheBytesItWasGiven) {
  const Bytes bytes = {0xFF, 0xFF, 0xFF, 0xFF};
  ByteReader r(bytes.data(), 3);
  r.skip(2);
  EXPECT_EQ(r.u8(), 0xFF);
  EXPECT_THROW(r.u8(), ByteReadError);
}

}  // namespace
}  // namespace tracker::protocol
