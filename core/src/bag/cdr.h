#pragma once
// A small reader of ROS 2 serialised messages: OMG CDR as XCDR1 (the rmw default), little or big endian,
// behind the 4-byte encapsulation header. Primitives are aligned to their size counted from the byte
// after that header; every length is checked against the bytes present, so a hostile length throws
// instead of reading past the buffer. (Private to core.)
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lidarbench/error.h"

namespace lb::bag {

// A message that does not hold what its type says; the text says what and at which byte offset.
class CdrError : public Error {
 public:
  explicit CdrError(const std::string& message) : Error(message) {}
};

class CdrReader {
 public:
  // Reads the encapsulation header (00 00 = big endian, 00 01 = little endian); anything else (XCDR2,
  // parameter lists) is refused.
  explicit CdrReader(std::span<const uint8_t> message);

  uint8_t u8();
  uint16_t u16();
  uint32_t u32();
  int32_t i32() { return static_cast<int32_t>(u32()); }
  uint64_t u64();
  float f32();
  double f64();
  bool boolean() { return u8() != 0; }
  // A string: u32 length including the terminating NUL, then the bytes.
  std::string string();
  // A sequence's element count, checked so that count × minElementBytes fits in what is left.
  uint32_t sequenceLength(size_t minElementBytes);
  // The next n bytes (no alignment).
  std::span<const uint8_t> bytes(size_t n);
  void align(size_t n);

  bool bigEndian() const { return bigEndian_; }
  size_t position() const { return pos_; }  // offset from the end of the encapsulation header
  size_t remaining() const { return body_.size() - pos_; }

 private:
  const uint8_t* take(size_t n, const char* what);

  std::span<const uint8_t> body_;
  size_t pos_ = 0;
  bool bigEndian_ = false;
};

// Writes XCDR1 little endian with its header (the MCAP writer and tests build messages with it).
class CdrWriter {
 public:
  CdrWriter();
  void u8(uint8_t v);
  void u16(uint16_t v);
  void u32(uint32_t v);
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  void u64(uint64_t v);
  void f32(float v);
  void f64(double v);
  void string(const std::string& s);
  void bytes(std::span<const uint8_t> data);
  void align(size_t n);
  const std::vector<uint8_t>& data() const { return out_; }
  std::vector<uint8_t> take() { return std::move(out_); }

 private:
  void put(const void* p, size_t n);
  std::vector<uint8_t> out_;
};

}  // namespace lb::bag
