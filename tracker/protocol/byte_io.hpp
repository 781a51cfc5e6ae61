// Little-endian fields, independent of the host's byte order: the one writer and reader for
// every binary format here (the wire protocol, the simulator's frame stream, the serial log,
// the diagnostics wire). Plain C++ (no OpenCV or Eigen): the protocol and the simulator use it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tracker::protocol {

static_assert(std::numeric_limits<float>::is_iec559 && std::numeric_limits<double>::is_iec559,
              "the formats carry IEEE-754 binary32 and binary64 floats");

// Appends fields to a byte vector.
class ByteWriter {
 public:
  explicit ByteWriter(size_t reserve = 0) { out_.reserve(reserve); }

  void u8(uint8_t v) { out_.push_back(v); }
  void u16(uint16_t v) { le(v, 2); }
  void u32(uint32_t v) { le(v, 4); }
  void i32(int32_t v) { le(static_cast<uint32_t>(v), 4); }
  void u64(uint64_t v) { le(v, 8); }
  void i64(int64_t v) { le(static_cast<uint64_t>(v), 8); }
  void f32(float v) {
    uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u32(bits);
  }
  void f64(double v) {
    uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void bytes(const uint8_t* data, size_t size) {
    if (size > 0) out_.insert(out_.end(), data, data + size);
  }
  // `count` zero bytes (reserved fields).
  void zeros(size_t count) { out_.insert(out_.end(), count, 0); }

  size_t size() const { return out_.size(); }
  const std::vector<uint8_t>& written() const { return out_; }
  std::vector<uint8_t> take() { return std::move(out_); }

 private:
  void le(uint64_t v, int size) {
    for (int i = 0; i < size; ++i) out_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  std::vector<uint8_t> out_;
};

// A read past the end: offset() is where the field began, wanted() its size.
class ByteReadError : public std::runtime_error {
 public:
  ByteReadError(size_t offset, size_t wanted, size_t size)
      : std::runtime_error("byte " + std::to_string(offset) + ": expected " +
                           std::to_string(wanted) + " more bytes, the data ends (" +
                           std::to_string(size) + " bytes)"),
        offset_(offset),
        wanted_(wanted),
        size_(size) {}
  size_t offset() const { return offset_; }
  size_t wanted() const { return wanted_; }
  size_t size() const { return size_; }

 private:
  size_t offset_, wanted_, size_;
};

// Reads fields in order from `size` bytes; throws ByteReadError rather than read past them.
class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  explicit ByteReader(const std::vector<uint8_t>& bytes) : ByteReader(bytes.data(), bytes.size()) {}

  uint8_t u8() { return static_cast<uint8_t>(le(1)); }
  uint16_t u16() { return static_cast<uint16_t>(le(2)); }
  uint32_t u32() { return static_cast<uint32_t>(le(4)); }
  int32_t i32() { return static_cast<int32_t>(u32()); }
  uint64_t u64() { return le(8); }
  int64_t i64() { return static_cast<int64_t>(le(8)); }
  float f32() {
    const uint32_t bits = u32();
    float v = 0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  double f64() {
    const uint64_t bits = u64();
    double v = 0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  // Moves `count` bytes on (reserved fields, a payload read elsewhere).
  void skip(size_t count) {
    require(count);
    pos_ += count;
  }

  size_t pos() const { return pos_; }
  size_t size() const { return size_; }
  size_t remaining() const { return size_ - pos_; }

 private:
  void require(size_t count) const {
    if (size_ - pos_ < count) throw ByteReadError(pos_, count, size_);
  }
  uint64_t le(int count) {
    require(static_cast<size_t>(count));
    uint64_t v = 0;
    for (int i = 0; i < count; ++i) v |= static_cast<uint64_t>(data_[pos_ + i]) << (8 * i);
    pos_ += static_cast<size_t>(count);
    return v;
  }
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace tracker::protocol
