#include "io/png16.h"

#include <zlib.h>

#include <stdexcept>

namespace lb::io {
namespace {

void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(v >> shift));
}

void chunk(std::vector<uint8_t>& out, const char type[4], const std::vector<uint8_t>& data) {
  put32(out, static_cast<uint32_t>(data.size()));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(out.size() - start));
  put32(out, static_cast<uint32_t>(crc));
}

}  // namespace

std::vector<uint8_t> encodePng16(int width, int height, std::span<const uint16_t> pixels,
                                 const std::vector<std::pair<std::string, std::string>>& text) {
  if (width <= 0 || height <= 0 || pixels.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
    throw std::invalid_argument("encodePng16: pixel count does not match width × height");
  // Scanlines: filter byte 0 (none), then big-endian samples.
  const size_t stride = 1 + 2 * static_cast<size_t>(width);
  std::vector<uint8_t> raw(stride * static_cast<size_t>(height));
  for (int y = 0; y < height; ++y) {
    uint8_t* row = raw.data() + stride * static_cast<size_t>(y);
    row[0] = 0;
    for (int x = 0; x < width; ++x) {
      const uint16_t v = pixels[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
      row[1 + 2 * x] = static_cast<uint8_t>(v >> 8);
      row[2 + 2 * x] = static_cast<uint8_t>(v & 0xFF);
    }
  }
  uLongf packedSize = compressBound(static_cast<uLong>(raw.size()));
  std::vector<uint8_t> packed(packedSize);
  if (compress2(packed.data(), &packedSize, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw std::runtime_error("encodePng16: zlib failed");
  packed.resize(packedSize);

  std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> header;
  put32(header, static_cast<uint32_t>(width));
  put32(header, static_cast<uint32_t>(height));
  header.insert(header.end(), {16, 0, 0, 0, 0});  // 16 bits, grayscale, deflate, filter 0, no interlace
  chunk(out, "IHDR", header);
  for (const auto& [key, value] : text) {
    std::vector<uint8_t> t(key.begin(), key.end());
    t.push_back(0);
    t.insert(t.end(), value.begin(), value.end());
    chunk(out, "tEXt", t);
  }
  chunk(out, "IDAT", packed);
  chunk(out, "IEND", {});
  return out;
}

}  // namespace lb::io
