#pragma once
// A minimal 16-bit grayscale PNG encoder (zlib), so core writes range images without Qt Gui or OpenCV.
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace lb::io {

// `pixels` row-major, width × height values; `text` becomes tEXt chunks (keyword, value; Latin-1).
std::vector<uint8_t> encodePng16(int width, int height, std::span<const uint16_t> pixels,
                                 const std::vector<std::pair<std::string, std::string>>& text = {});

}  // namespace lb::io
