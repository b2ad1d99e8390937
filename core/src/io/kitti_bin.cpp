// KITTI Velodyne .bin: headerless little-endian float32 records x, y, z, intensity (16 bytes each).
#include <QCoreApplication>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include "io/io_util.h"
#include "lidarbench/atomic_file.h"
#include "lidarbench/error.h"
#include "lidarbench/io/formats.h"

namespace lb {
namespace {

constexpr size_t kRecord = 16;
constexpr size_t kChunkRecords = 1 << 16;  // streamed files: 1 MiB at a time

void checkSize(uint64_t bytes, const QString& o) {
  if (bytes == 0)
    throw Error(QCoreApplication::translate("lb::Kitti", "%1: empty file").arg(o).toStdString());
  if (bytes % kRecord != 0) {
    throw Error(QCoreApplication::translate(
                    "lb::Kitti", "%1: size %2 is not a multiple of 16 bytes (float32 x, y, z, intensity)")
                    .arg(o)
                    .arg(bytes)
                    .toStdString());
  }
}

Frame sizedFrame(size_t n) {
  Frame f;
  f.attributes = Frame::kIntensity;
  f.resize(n);
  return f;
}

// Records [first, first + count) of the frame from `bytes`; returns how many have non-finite coordinates
// (the caller refuses the file then).
int64_t convertRecords(const uint8_t* bytes, size_t first, size_t count, Frame& f) {
  int64_t nonFinite = 0;
  for (size_t k = 0; k < count; ++k) {
    float v[4];
    std::memcpy(v, bytes + kRecord * k, kRecord);  // x86-64 and ARM64 are little-endian like the format
    const size_t i = first + k;
    nonFinite += !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]);
    f.x[i] = v[0];
    f.y[i] = v[1];
    f.z[i] = v[2];
    f.intensity[i] = std::isfinite(v[3]) ? v[3] : 0.0f;
  }
  return nonFinite;
}

[[noreturn]] void refuseNonFinite(const QString& o, int64_t nonFinite, size_t n) {
  throw Error(QCoreApplication::translate("lb::Kitti", "%1: %2 of %3 points have NaN or infinite coordinates")
                  .arg(o)
                  .arg(nonFinite)
                  .arg(n)
                  .toStdString());
}

// Absolute float coordinates of points [first, first + count) as records.
void encodeRecords(const Frame& frame, size_t first, size_t count, uint8_t* out) {
  for (size_t k = 0; k < count; ++k) {
    const size_t i = first + k;
    // KITTI has no origin field: write absolute coordinates (float precision is what the format has).
    const float v[4] = {static_cast<float>(frame.origin[0] + frame.x[i]),
                        static_cast<float>(frame.origin[1] + frame.y[i]),
                        static_cast<float>(frame.origin[2] + frame.z[i]), frame.intensity[i]};
    std::memcpy(out + kRecord * k, v, kRecord);
  }
}

}  // namespace

Frame parseKittiBin(std::span<const uint8_t> bytes, const std::string& origin) {
  const QString o = QString::fromStdString(origin);
  checkSize(bytes.size(), o);
  const size_t n = bytes.size() / kRecord;
  Frame f = sizedFrame(n);
  const int64_t nonFinite = convertRecords(bytes.data(), 0, n, f);
  if (nonFinite > 0) refuseNonFinite(o, nonFinite, n);
  return f;
}

std::vector<uint8_t> encodeKittiBin(const Frame& frame) {
  std::vector<uint8_t> bytes(frame.size() * kRecord);
  encodeRecords(frame, 0, frame.size(), bytes.data());
  return bytes;
}

namespace io {

Frame readKittiBinFile(const std::string& path) {
  const QString o = QString::fromStdString(path);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
    throw Error(QCoreApplication::translate("lb::AtomicFile", "%1: cannot open: %2")
                    .arg(o, QString::fromStdString(std::strerror(errno)))
                    .toStdString());
  const auto size = static_cast<uint64_t>(in.tellg());
  checkSize(size, o);
  in.seekg(0);
  const size_t n = size / kRecord;
  Frame f = sizedFrame(n);
  std::vector<uint8_t> chunk(kChunkRecords * kRecord);
  int64_t nonFinite = 0;
  for (size_t first = 0; first < n; first += kChunkRecords) {
    const size_t count = std::min(kChunkRecords, n - first);
    if (!in.read(reinterpret_cast<char*>(chunk.data()), static_cast<std::streamsize>(count * kRecord)))
      throw Error(QCoreApplication::translate("lb::Kitti", "%1: read error after %2 of %3 points")
                      .arg(o)
                      .arg(first)
                      .arg(n)
                      .toStdString());
    nonFinite += convertRecords(chunk.data(), first, count, f);
  }
  if (nonFinite > 0) refuseNonFinite(o, nonFinite, n);
  return f;
}

void writeKittiBinFile(const std::string& path, const Frame& frame) {
  AtomicFileWriter out(path);
  std::vector<uint8_t> chunk(kChunkRecords * kRecord);
  for (size_t first = 0; first < frame.size(); first += kChunkRecords) {
    const size_t count = std::min(kChunkRecords, frame.size() - first);
    encodeRecords(frame, first, count, chunk.data());
    out.write(std::span<const uint8_t>(chunk.data(), count * kRecord));
  }
  out.commit();
}

}  // namespace io
}  // namespace lb
