// docs/simlink.md's golden bytes: the frame (header, arrival records, pixels) and the ack
// printed there must be what the real encoders write, and must decode to the values the
// page states. The test reads the blocks from the page itself, so the doc cannot drift.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tracker/simlink/sim_frame_stream.hpp"

namespace tracker::simstream {
namespace {

using Bytes = std::vector<uint8_t>;

// The hex bytes of the code block after `<!-- golden:NAME -->`; every token before a `//`
// must be a two-digit hex byte or `|`.
Bytes goldenBlock(const std::string& name) {
  std::ifstream in(std::string(AIMLOOP_SOURCE_DIR) + "/docs/simlink.md");
  EXPECT_TRUE(in) << "cannot read docs/simlink.md";
  std::string line;
  while (std::getline(in, line) && line != "<!-- golden:" + name + " -->") {
  }
  EXPECT_TRUE(std::getline(in, line) && line.rfind("```", 0) == 0)
      << name << ": no code block after the marker";
  Bytes bytes;
  while (std::getline(in, line) && line.rfind("```", 0) != 0) {
    std::istringstream tokens(line.substr(0, line.find("//")));
    for (std::string t; tokens >> t;) {
      if (t == "|") continue;
      size_t used = 0;
      const unsigned long value = t.size() == 2 ? std::stoul(t, &used, 16) : 0;
      EXPECT_EQ(used, 2u) << name << ": \"" << t << "\" is not a hex byte in: " << line;
      bytes.push_back(static_cast<uint8_t>(value));
    }
  }
  return bytes;
}

std::string hex(const Bytes& bytes) {
  std::string out;
  char buf[4];
  for (size_t i = 0; i < bytes.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "%02X", bytes[i]);
    out += (i % 16 == 0 ? "\n" : " ") + std::string(buf);
  }
  return out;
}

// The example of the page: frame 7, 4 x 2 px, two serial chunks since the previous frame.
SimFrameHeader exampleHeader() {
  SimFrameHeader h;
  h.seq = 7;
  h.width = 4;
  h.height = 2;
  h.serial_bytes = 164;
  h.stamp_ns = 2'600'002'100;
  h.host_now_ns = 2'600'005'100;
  return h;
}

const std::vector<SerialArrival> kArrivals = {{123, 2'600'003'102}, {164, 2'600'004'102}};

// Top row red, green, blue, white; bottom row arbitrary, so byte order shows.
cv::Mat examplePixels() {
  cv::Mat image(2, 4, CV_8UC3);
  const cv::Vec3b row0[] = {{0, 0, 255}, {0, 255, 0}, {255, 0, 0}, {255, 255, 255}};
  const cv::Vec3b row1[] = {
      {0x10, 0x20, 0x30}, {0x40, 0x50, 0x60}, {0x70, 0x80, 0x90}, {0xA0, 0xB0, 0xC0}};
  for (int x = 0; x < 4; ++x) {
    image.at<cv::Vec3b>(0, x) = row0[x];
    image.at<cv::Vec3b>(1, x) = row1[x];
  }
  return image;
}

TEST(SimlinkGoldenTest, FrameBytesAreTheEncoders) {
  const Bytes doc = goldenBlock("frame");
  Bytes encoded = encodeFramePrefix(exampleHeader(), kArrivals);
  const cv::Mat pixels = examplePixels();
  encoded.insert(encoded.end(), pixels.data, pixels.data + pixels.total() * pixels.elemSize());
  EXPECT_EQ(doc, encoded) << "docs/simlink.md:" << hex(doc) << "\nencoder:" << hex(encoded);
}

TEST(SimlinkGoldenTest, FrameBytesDecodeToTheStatedValues) {
  const Bytes doc = goldenBlock("frame");
  ASSERT_EQ(doc.size(), kHeaderSize + 2 * kArrivalSize + 4 * 2 * 3);
  const auto header = decodeHeader(doc.data());
  ASSERT_TRUE(header);
  EXPECT_EQ(header->seq, 7u);
  EXPECT_EQ(header->width, 4u);
  EXPECT_EQ(header->height, 2u);
  EXPECT_EQ(header->serial_bytes, 164u);
  EXPECT_EQ(header->stamp_ns, 2'600'002'100);
  EXPECT_EQ(header->host_now_ns, 2'600'005'100);
  ASSERT_EQ(header->arrivals, 2u);
  for (size_t i = 0; i < 2; ++i) {
    const auto a = decodeArrival(&doc[kHeaderSize + i * kArrivalSize]);
    ASSERT_TRUE(a) << i;
    EXPECT_EQ(a->bytes_end, kArrivals[i].bytes_end) << i;
    EXPECT_EQ(a->host_ns, kArrivals[i].host_ns) << i;
  }
  EXPECT_EQ(kArrivals.back().bytes_end, header->serial_bytes);
  const uint8_t* pixels = &doc[kHeaderSize + 2 * kArrivalSize];
  EXPECT_EQ(pixels[2], 0xFF) << "top-left pixel is red: B, G, R order";
  EXPECT_EQ(pixels[4 * 3], 0x10) << "row 1 starts after 4 pixels, no padding";
  EXPECT_EQ(header->imageBytes(), 24u);
}

TEST(SimlinkGoldenTest, AckBytesAreTheEncodersAndDecode) {
  const Bytes doc = goldenBlock("ack");
  const auto encoded = encodeAck({7, 86, 0});
  EXPECT_EQ(doc, Bytes(encoded.begin(), encoded.end())) << "docs/simlink.md:" << hex(doc);
  ASSERT_EQ(doc.size(), kAckSize);
  const auto ack = decodeAck(doc.data());
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->seq, 7u);
  EXPECT_EQ(ack->serial_bytes, 86u);
  EXPECT_EQ(ack->diagnostics_bytes, 0u);
}

// The reserved words are checked: a doc or a client that fills them is refused.
TEST(SimlinkGoldenTest, ReservedFieldsMustBeZero) {
  Bytes doc = goldenBlock("frame");
  doc[6] = 1;
  EXPECT_FALSE(decodeHeader(doc.data()));
  doc = goldenBlock("frame");
  doc[kHeaderSize + 4] = 1;
  EXPECT_FALSE(decodeArrival(&doc[kHeaderSize]));
}

}  // namespace
}  // namespace tracker::simstream
