#pragma once
// MCAP container format (mcap.dev/spec, major version 0), the parts both the reader and the writer need:
// opcodes, little-endian fields, CRC-32 and chunk compression. (Private to core.)
//
// File: magic (89 'MCAP' '0' \r \n), records <opcode u8><length u64><content>, magic. Strings and byte
// arrays are prefixed by a u32 length, maps by their u32 byte length; integers are little endian.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lb::bag::mcap {

inline constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

uint32_t crc32(std::span<const uint8_t> bytes, uint32_t crc = 0);

// Decompresses a chunk's records ("", "zstd" or "lz4" frames) to exactly `uncompressedSize` bytes; throws
// lb::Error with `what` for an unknown compression, corrupt data or a size that does not match.
std::vector<uint8_t> decompress(const std::string& compression, std::span<const uint8_t> data,
                                uint64_t uncompressedSize, const std::string& what);
std::vector<uint8_t> compress(const std::string& compression, std::span<const uint8_t> data);

// Bounds-checked little-endian reading of one record's content; throws lb::Error with `what`.
class Fields {
 public:
  Fields(std::span<const uint8_t> content, std::string what) : c_(content), what_(std::move(what)) {}
  uint8_t u8();
  uint16_t u16();
  uint32_t u32();
  uint64_t u64();
  std::string string();
  std::span<const uint8_t> bytes32();  // u32 length + bytes
  std::span<const uint8_t> bytes64();  // u64 length + bytes
  std::span<const uint8_t> map();      // u32 byte length + entries (parsed by the caller)
  std::span<const uint8_t> rest();     // everything left
  size_t remaining() const { return c_.size() - pos_; }

 private:
  const uint8_t* take(size_t n);
  std::span<const uint8_t> c_;
  size_t pos_ = 0;
  std::string what_;
};

// Appends little-endian fields.
struct Out {
  std::vector<uint8_t> b;
  void u8(uint8_t v) { b.push_back(v); }
  void u16(uint16_t v) { put(v, 2); }
  void u32(uint32_t v) { put(v, 4); }
  void u64(uint64_t v) { put(v, 8); }
  void string(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
  void bytes(std::span<const uint8_t> d) { b.insert(b.end(), d.begin(), d.end()); }
  void record(uint8_t op, std::span<const uint8_t> content) {
    u8(op);
    u64(content.size());
    bytes(content);
  }
  void put(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
};

}  // namespace lb::bag::mcap
