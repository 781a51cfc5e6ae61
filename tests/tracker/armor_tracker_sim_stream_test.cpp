// The simulator frame stream's header and ack codec (tracker/drivers/sim_frame_stream.hpp).
#include <gtest/gtest.h>

#include "tracker/drivers/sim_frame_stream.hpp"

using namespace tracker::simstream;

TEST(SimFrameStream, HeaderBytesAreTheDocumentedLayout) {
  SimFrameHeader h;
  h.seq = 0x01020304;
  h.width = 1280;
  h.height = 1024;
  h.stamp_ns = -2;  // a negative stamp must survive (two's complement)
  const auto b = encodeHeader(h);
  ASSERT_EQ(b.size(), 32u);
  const uint8_t expected[32] = {
      'A',  'I',  'M',  'F',  1,    0,    0,    0,      // magic, version, reserved
      4,    3,    2,    1,    0x00, 0x05, 0,    0,      // seq, width
      0x00, 0x04, 0,    0,    0,    0,    0,    0,      // height, serial_bytes
      0xFE, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};  // stamp_ns
  for (size_t i = 0; i < 32; ++i) EXPECT_EQ(b[i], expected[i]) << "byte " << i;
  const auto back = decodeHeader(b.data());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->seq, h.seq);
  EXPECT_EQ(back->width, h.width);
  EXPECT_EQ(back->height, h.height);
  EXPECT_EQ(back->stamp_ns, h.stamp_ns);
  EXPECT_EQ(back->imageBytes(), 1280u * 1024u * 3u);
}

TEST(SimFrameStream, CorruptHeadersAreRefused) {
  SimFrameHeader h{7, 640, 480, 123456789};
  const auto good = encodeHeader(h);
  for (size_t byte : {0, 4, 6}) {  // magic, version, reserved
    auto bad = good;
    bad[byte] ^= 0x01;
    EXPECT_FALSE(decodeHeader(bad.data())) << "byte " << byte;
  }
  EXPECT_FALSE(decodeHeader(encodeHeader({1, 0, 480, 0}).data()));
  EXPECT_FALSE(decodeHeader(encodeHeader({1, kMaxDimension + 1, 480, 0}).data()));
  EXPECT_TRUE(decodeHeader(encodeHeader({1, kMaxDimension, kMaxDimension, 0}).data()));
}

TEST(SimFrameStream, AckRoundTripAndLayout) {
  const auto b = encodeAck({0xA1B2C3D4, 1});
  ASSERT_EQ(b.size(), 16u);
  const uint8_t expected[16] = {'A', 'I', 'M', 'K', 0xD4, 0xC3, 0xB2, 0xA1, 1, 0, 0, 0, 0, 0, 0, 0};
  for (size_t i = 0; i < 16; ++i) EXPECT_EQ(b[i], expected[i]) << "byte " << i;
  const auto back = decodeAck(b.data());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->seq, 0xA1B2C3D4u);
  EXPECT_EQ(back->commands_sent, 1u);
  auto bad = b;
  bad[8] = 2;  // at most one command per frame
  EXPECT_FALSE(decodeAck(bad.data()));
  bad = b;
  bad[0] = 'X';
  EXPECT_FALSE(decodeAck(bad.data()));
}
