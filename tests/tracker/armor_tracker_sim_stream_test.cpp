// The simulator frame stream's header, arrival and ack codec
// (tracker/drivers/sim_frame_stream.hpp).
#include <gtest/gtest.h>

#include "tracker/simlink/sim_frame_stream.hpp"

using namespace tracker::simstream;

namespace {
SimFrameHeader sampleHeader() {
  SimFrameHeader h;
  h.seq = 0x01020304;
  h.width = 1280;
  h.height = 1024;
  h.stamp_ns = -2;  // a negative stamp must survive (two's complement)
  h.host_now_ns = 0x0102030405060708;
  h.serial_bytes = 0xAABBCCDD;
  h.arrivals = 3;
  return h;
}
}  // namespace

TEST(SimFrameStream, HeaderBytesAreTheDocumentedLayout) {
  const SimFrameHeader h = sampleHeader();
  const auto b = encodeHeader(h);
  ASSERT_EQ(b.size(), 48u);
  const uint8_t expected[48] = {
      'A',  'I',  'M',  'F',  2,    0,    0,    0,     // magic, version, reserved
      4,    3,    2,    1,    0x00, 0x05, 0,    0,     // seq, width
      0x00, 0x04, 0,    0,    0xDD, 0xCC, 0xBB, 0xAA,  // height, serial_bytes
      0xFE, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,  // stamp_ns
      8,    7,    6,    5,    4,    3,    2,    1,     // host_now_ns
      3,    0,    0,    0,    0,    0,    0,    0};    // arrivals, reserved
  for (size_t i = 0; i < 48; ++i) EXPECT_EQ(b[i], expected[i]) << "byte " << i;
  const auto back = decodeHeader(b.data());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->seq, h.seq);
  EXPECT_EQ(back->width, h.width);
  EXPECT_EQ(back->height, h.height);
  EXPECT_EQ(back->stamp_ns, h.stamp_ns);
  EXPECT_EQ(back->host_now_ns, h.host_now_ns);
  EXPECT_EQ(back->serial_bytes, h.serial_bytes);
  EXPECT_EQ(back->arrivals, 3u);
  EXPECT_EQ(back->imageBytes(), 1280u * 1024u * 3u);
}

TEST(SimFrameStream, CorruptHeadersAreRefused) {
  const auto good = encodeHeader(sampleHeader());
  for (size_t byte : {0, 4, 6, 44}) {  // magic, version, reserved, reserved
    auto bad = good;
    bad[byte] ^= 0x01;
    EXPECT_FALSE(decodeHeader(bad.data())) << "byte " << byte;
  }
  SimFrameHeader h = sampleHeader();
  h.width = 0;
  EXPECT_FALSE(decodeHeader(encodeHeader(h).data()));
  h.width = kMaxDimension + 1;
  EXPECT_FALSE(decodeHeader(encodeHeader(h).data()));
  h.width = h.height = kMaxDimension;
  EXPECT_TRUE(decodeHeader(encodeHeader(h).data()));
  h.arrivals = kMaxArrivals + 1;
  EXPECT_FALSE(decodeHeader(encodeHeader(h).data()));
}

TEST(SimFrameStream, ArrivalRoundTripAndLayout) {
  const auto b = encodeArrival({0x11223344, -1});
  ASSERT_EQ(b.size(), 16u);
  const uint8_t expected[16] = {0x44, 0x33, 0x22, 0x11, 0,    0,    0,    0,
                                0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  for (size_t i = 0; i < 16; ++i) EXPECT_EQ(b[i], expected[i]) << "byte " << i;
  const auto back = decodeArrival(b.data());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->bytes_end, 0x11223344u);
  EXPECT_EQ(back->host_ns, -1);
  auto bad = b;
  bad[5] = 1;  // reserved
  EXPECT_FALSE(decodeArrival(bad.data()));
}

TEST(SimFrameStream, AckRoundTripAndLayout) {
  const auto b = encodeAck({0xA1B2C3D4, 60, 300});
  ASSERT_EQ(b.size(), 16u);
  const uint8_t expected[16] = {'A', 'I', 'M', 'K', 0xD4, 0xC3, 0xB2, 0xA1,
                                60,  0,   0,   0,   0x2C, 0x01, 0,    0};
  for (size_t i = 0; i < 16; ++i) EXPECT_EQ(b[i], expected[i]) << "byte " << i;
  const auto back = decodeAck(b.data());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->seq, 0xA1B2C3D4u);
  EXPECT_EQ(back->serial_bytes, 60u);
  EXPECT_EQ(back->diagnostics_bytes, 300u);
  auto bad = b;
  bad[15] = 0x10;  // 256 MiB of diagnostics: corrupt
  EXPECT_FALSE(decodeAck(bad.data()));
  bad = b;
  bad[0] = 'X';
  EXPECT_FALSE(decodeAck(bad.data()));
}

TEST(SimFrameStream, FramePrefixIsTheHeaderThenTheArrivals) {
  SimFrameHeader h = sampleHeader();
  h.arrivals = 0;  // set from the records
  const std::vector<SerialArrival> arrivals = {{10, 5}, {20, 6}};
  const std::vector<uint8_t> prefix = encodeFramePrefix(h, arrivals);
  ASSERT_EQ(prefix.size(), kHeaderSize + 2 * kArrivalSize);
  const auto header = decodeHeader(prefix.data());
  ASSERT_TRUE(header);
  EXPECT_EQ(header->arrivals, 2u);
  const auto second = decodeArrival(prefix.data() + kHeaderSize + kArrivalSize);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->bytes_end, 20u);
  EXPECT_EQ(second->host_ns, 6);
}
