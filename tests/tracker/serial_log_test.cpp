// The --record / --replay serial log: the documented byte layout, read back, and truncated or
// foreign files refused.
#include "tracker/drivers/serial_log.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tracker/drivers/camera_driver.hpp"

namespace tracker::drivers {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<uint8_t>;

class SerialLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/serial_log_test.XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    path_ = (dir_ / "serial.log").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  Bytes fileBytes() const {
    std::ifstream in(path_, std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  void writeFile(const Bytes& bytes) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(SerialLogTest, RecordsAreTheDocumentedLayout) {
  {
    SerialLogWriter w(path_);
    const uint8_t data[] = {0xA5, 0x00, 0x7F};
    w.writeBytes(0x0102030405060708, data, sizeof data);
    w.writeBytes(-2, nullptr, 0);
  }
  const Bytes expected = {'A',  'I',  'M',  'S',  'L',  'O',  'G',  '1',   // magic
                          0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01,  // host_t_ns
                          0x03, 0x00, 0x00, 0x00,                          // length
                          0xA5, 0x00, 0x7F,                                // bytes
                          0xFE, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,  // host_t_ns -2
                          0x00, 0x00, 0x00, 0x00};                         // length 0
  EXPECT_EQ(fileBytes(), expected);

  SerialLogReader r(path_);
  SerialLogRecord record;
  ASSERT_TRUE(r.next(record));
  EXPECT_EQ(record.host_t_ns, 0x0102030405060708);
  EXPECT_EQ(record.bytes, (Bytes{0xA5, 0x00, 0x7F}));
  ASSERT_TRUE(r.next(record));
  EXPECT_EQ(record.host_t_ns, -2);
  EXPECT_TRUE(record.bytes.empty());
  EXPECT_FALSE(r.next(record));
}

TEST_F(SerialLogTest, TruncatedRecordsAreRefused) {
  const Bytes whole = {'A', 'I', 'M', 'S', 'L', 'O', 'G', '1', 1, 0, 0,
                       0,   0,   0,   0,   0,   2,   0,   0,   0, 9, 9};
  writeFile(Bytes(whole.begin(), whole.end() - 1));  // one payload byte short
  {
    SerialLogReader r(path_);
    SerialLogRecord record;
    EXPECT_THROW(r.next(record), DriverError);
  }
  writeFile(Bytes(whole.begin(), whole.begin() + 8 + 11));  // header one byte short
  SerialLogReader r(path_);
  SerialLogRecord record;
  EXPECT_THROW(r.next(record), DriverError);
}

TEST_F(SerialLogTest, ForeignFilesAndCorruptLengthsAreRefused) {
  writeFile({'N', 'O', 'T', 'A', 'L', 'O', 'G', '!'});
  EXPECT_THROW(SerialLogReader{path_}, DriverError);
  // A length of 2^24 + 1 bytes: corrupt, refused before allocating it.
  writeFile({'A', 'I', 'M', 'S', 'L', 'O', 'G', '1', 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1});
  SerialLogReader r(path_);
  SerialLogRecord record;
  EXPECT_THROW(r.next(record), DriverError);
}

}  // namespace
}  // namespace tracker::drivers
