// LAS writer. A frame read from LAS is written back with its own version, point format, scale, offset,
// VLRs, EVLRs, extra bytes and every record field; only what the Frame (or the labels) changed is
// re-encoded. Other frames become LAS 1.4, point format 6 (7 with RGB), millimetre scale, with the ring
// as an extra-bytes field. Counts, points-by-return and bounds are always recomputed.
#include <QCoreApplication>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

#include "io/io_util.h"
#include "io/las_layout.h"
#include "lidarbench/atomic_file.h"
#include "lidarbench/build_info.h"
#include "lidarbench/class_table.h"
#include "lidarbench/io/formats.h"
#include "lidarbench/labels.h"

namespace lb {
namespace {

using namespace io::las;

const RawAttribute* findRaw(const Frame& f, const char* name, uint32_t stride) {
  for (const RawAttribute& a : f.rawAttributes)
    if (a.name == name && a.stride == stride && a.data.size() == size_t(stride) * f.size()) return &a;
  return nullptr;
}

std::vector<uint8_t> ringExtraBytesVlr() {
  io::ByteWriter w;
  w.put<uint16_t>(0);
  w.putFixedString("LASF_Spec", 16);
  w.put<uint16_t>(4);
  w.put<uint16_t>(static_cast<uint16_t>(kExtraBytesDescriptor));
  w.putFixedString("Extra Bytes", 32);
  w.putZeros(2);
  w.put<uint8_t>(3);  // unsigned short
  w.put<uint8_t>(0);  // no options (no_data, min, max, scale, offset unused)
  w.putFixedString("ring", 32);
  w.putZeros(160 - 36);
  w.putFixedString("laser ring, 0 = lowest", 32);
  return w.take();
}

// Chooses an offset per axis so every point fits a 32-bit integer at `scale`; false if none does.
bool fitOffsets(const io::Bounds3& b, const Vec3d& scale, Vec3d& offset, bool keepGiven) {
  for (int k = 0; k < 3; ++k) {
    auto fits = [&](double o) {
      const double a = (b.lo[size_t(k)] - o) / scale[size_t(k)], c = (b.hi[size_t(k)] - o) / scale[size_t(k)];
      return std::min(a, c) >= -2147483000.0 && std::max(a, c) <= 2147483000.0;  // scales may be negative
    };
    if (b.empty() || (keepGiven && fits(offset[size_t(k)]))) continue;
    const double mid = std::round(0.5 * (b.lo[size_t(k)] + b.hi[size_t(k)]));
    if (!fits(mid)) return false;
    offset[size_t(k)] = mid;
  }
  return true;
}

// Where the encoded file goes, front to back; the header is written first as a placeholder and again
// once the points are (counts and bounds are only known then).
class LasSink {
 public:
  virtual ~LasSink() = default;
  virtual void write(std::span<const uint8_t> bytes) = 0;
  virtual void writeAt(uint64_t offset, std::span<const uint8_t> bytes) = 0;
};

class VectorSink : public LasSink {
 public:
  void write(std::span<const uint8_t> b) override { bytes.insert(bytes.end(), b.begin(), b.end()); }
  void writeAt(uint64_t offset, std::span<const uint8_t> b) override {
    std::copy(b.begin(), b.end(), bytes.begin() + static_cast<ptrdiff_t>(offset));
  }
  std::vector<uint8_t> bytes;
};

class FileSink : public LasSink {
 public:
  explicit FileSink(AtomicFileWriter& out) : out_(out) {}
  void write(std::span<const uint8_t> b) override { out_.write(b); }
  void writeAt(uint64_t offset, std::span<const uint8_t> b) override { out_.writeAt(offset, b); }

 private:
  AtomicFileWriter& out_;
};

constexpr size_t kChunkPoints = 1 << 15;  // points encoded per write

void writeLas(const Frame& frame, std::span<const uint32_t> labels, const WriteOptions& options,
              LasSink& sink) {
  const size_t n = frame.size();
  if (!labels.empty() && labels.size() != n)
    throw Error(QCoreApplication::translate("lb::Las", "%1 labels for %2 points")
                    .arg(labels.size())
                    .arg(n)
                    .toStdString());

  // The frame's own LAS header, when it has a usable one.
  LasInfo src;
  src.pointFormat = -1;
  const auto hb = frame.formatBlobs.find("las.header");
  if (hb != frame.formatBlobs.end() && hb->second.size() >= kHeader12) {
    io::readLasHeaderFields(hb->second, src);
    bool ok = src.versionMajor == 1 && src.versionMinor <= 4 && src.pointFormat <= 10 &&
              hb->second.size() >= minimumHeaderSize(src.versionMinor);
    for (int k = 0; k < 3; ++k)
      ok = ok && std::isfinite(src.scale[size_t(k)]) && src.scale[size_t(k)] != 0 &&
           std::isfinite(src.offset[size_t(k)]);
    if (!ok) src.pointFormat = -1;
  }
  const bool fromLas = src.pointFormat >= 0;
  const RawAttribute* rawRgb = findRaw(frame, "las.rgb", 6);

  int format = 6, minor = 4;
  Vec3d scale{0.001, 0.001, 0.001}, offset = frame.origin;
  std::vector<uint8_t> header(kHeader14, 0);
  std::vector<std::vector<uint8_t>> vlrs;
  std::vector<uint8_t> evlrs;
  const RawAttribute* rawPoint = nullptr;
  const RawAttribute* rawExtra = nullptr;
  uint32_t extraBytes = 0;
  uint16_t globalEncoding = 0x10;  // WKT, as 1.4 requires for formats 6–10
  if (fromLas) {
    format = src.pointFormat;
    minor = src.versionMinor;
    scale = src.scale;
    offset = src.offset;
    header = hb->second;
    globalEncoding = src.globalEncoding;
    const uint32_t minSize = lasMinimumRecordLength(format);
    rawPoint = findRaw(frame, "las.point", minSize);
    if (src.recordLength > minSize) rawExtra = findRaw(frame, "las.extra_bytes", src.recordLength - minSize);
    extraBytes = rawExtra ? rawExtra->stride : 0;
    const auto vb = frame.formatBlobs.find("las.vlrs");
    if (vb != frame.formatBlobs.end()) {
      for (const io::LasVlr& v : io::parseLasRecords(vb->second, -1, false, frame.sourceName)) {
        if (!rawExtra && io::isExtraBytesVlr(v.info)) continue;  // the extra bytes are not written
        vlrs.emplace_back(vb->second.begin() + static_cast<ptrdiff_t>(v.start),
                          vb->second.begin() + static_cast<ptrdiff_t>(v.start + v.size));
      }
    }
    const auto eb = frame.formatBlobs.find("las.evlrs");
    if (minor >= 3 && eb != frame.formatBlobs.end()) evlrs = eb->second;
  } else {
    if (rawRgb) format = 7;
    if (frame.has(Frame::kRing)) {
      extraBytes = 2;
      vlrs.push_back(ringExtraBytesVlr());
    }
  }
  const io::LasRecordLayout rec = io::lasRecordLayout(format);
  const uint32_t recordLength = rec.minSize + extraBytes;

  // Coordinates: keep the stored integers of unchanged points, re-encode the others.
  io::Bounds3 bounds;
  for (size_t i = 0; i < n; ++i) {
    const Vec3d a = frame.absolute(i);
    bounds.add(a[0], a[1], a[2]);
  }
  const Vec3d givenOffset = offset;
  if (!fitOffsets(bounds, scale, offset, true)) {
    throw Error(QCoreApplication::translate(
                    "lb::Las", "the points span more than 32-bit LAS integers can hold at scale %1")
                    .arg(scale[0])
                    .toStdString());
  }
  const bool offsetKept = offset == givenOffset;

  const LasClassMap defaultMap;
  const LasClassMap& classes = options.lasClasses ? *options.lasClasses : defaultMap;
  float intensityScale = 1.0f;
  if (!fromLas && n > 0) {
    // Reflectance in [0, 1] (KITTI) uses the 16-bit range, as LAS asks for normalised intensities.
    const auto [mn, mx] = std::minmax_element(frame.intensity.begin(), frame.intensity.end());
    const bool fractional = std::any_of(frame.intensity.begin(), frame.intensity.end(),
                                        [](float v) { return v != std::floor(v); });
    if (*mn >= 0.0f && *mx <= 1.0f && fractional) intensityScale = 65535.0f;
  }

  size_t vlrBytes = 0;
  for (const auto& v : vlrs) vlrBytes += v.size();
  const uint64_t pointOffset = header.size() + vlrBytes;
  if (pointOffset > UINT32_MAX)
    throw Error(
        QCoreApplication::translate("lb::Las", "the VLRs are too large for a LAS header").toStdString());
  sink.write(header);  // a placeholder, completed below
  for (const auto& v : vlrs) sink.write(v);

  std::vector<uint8_t> points(std::min(n, kChunkPoints) * recordLength);
  uint64_t byReturn[15] = {};
  io::Bounds3 written;
  const int maxReturn = rec.extended ? 15 : 7;
  for (size_t i = 0; i < n; ++i) {
    if (i % kChunkPoints == 0) std::fill(points.begin(), points.end(), uint8_t(0));
    uint8_t* p = points.data() + (i % kChunkPoints) * recordLength;
    const uint8_t* raw = rawPoint ? rawPoint->data.data() + i * rec.minSize : nullptr;
    if (raw) std::copy_n(raw, rec.minSize, p);
    const float rel[3] = {frame.x[i], frame.y[i], frame.z[i]};
    int32_t xyz[3];
    for (int k = 0; k < 3; ++k) {
      const double abs = frame.origin[size_t(k)] + double(rel[k]);
      const double s = scale[size_t(k)], o = offset[size_t(k)];
      bool useRaw = false;
      if (raw && offsetKept) {
        const int32_t stored = io::loadLE<int32_t>(raw + 4 * k);
        const double tol = 0.5 * std::abs(s) + std::abs(double(rel[k])) * 2.4e-7 + 1e-9;
        useRaw = std::abs(abs - (double(stored) * s + o)) <= tol;
        xyz[k] = stored;
      }
      if (!useRaw) xyz[k] = static_cast<int32_t>(std::llround((abs - o) / s));
      io::storeLE<int32_t>(p + 4 * k, xyz[k]);
    }
    written.add(xyz[0] * scale[0] + offset[0], xyz[1] * scale[1] + offset[1], xyz[2] * scale[2] + offset[2]);

    const float inten = frame.intensity[i] * intensityScale;
    const uint16_t storedIntensity = raw ? io::loadLE<uint16_t>(raw + 12) : 0;
    if (!raw || std::lround(inten) != storedIntensity) {
      io::storeLE<uint16_t>(p + 12, static_cast<uint16_t>(std::clamp(std::lround(inten), 0L, 65535L)));
    }

    // Return number and count: stored values when they agree with returnIndex.
    int rn = 0, nr = 0;
    const uint8_t rb = raw ? raw[14] : 0;
    if (raw) {
      rn = rec.extended ? (rb & 0x0F) : (rb & 0x07);
      nr = rec.extended ? (rb >> 4) : ((rb >> 3) & 0x07);
    }
    if (!raw || std::max(rn, 1) - 1 != frame.returnIndex[i]) {
      rn = std::min(int(frame.returnIndex[i]) + 1, maxReturn);
      nr = std::max(nr, rn);
    }
    p[14] = rec.extended ? static_cast<uint8_t>(rn | (nr << 4))
                         : static_cast<uint8_t>((rb & 0xC0) | rn | (nr << 3));
    if (rn >= 1 && rn <= 15) ++byReturn[rn - 1];

    // Classification: the stored code when it still maps to the label's class.
    const int codeAt = rec.extended ? 16 : 15;
    const uint8_t storedCode = raw ? (rec.extended ? raw[16] : (raw[15] & 0x1F)) : 0;
    uint8_t code = storedCode;
    if (!labels.empty()) {
      const uint16_t cls = labelClass(labels[i]);
      if (!raw || classes.toClass(storedCode) != cls) code = classes.toLas(cls);
    }
    if (rec.extended) {
      p[codeAt] = code;
    } else {
      if (code > 31) {
        throw Error(QCoreApplication::translate(
                        "lb::Las", "class %1 maps to LAS code %2, but point format %3 stores codes 0–31")
                        .arg(labelClass(labels[i]))
                        .arg(code)
                        .arg(format)
                        .toStdString());
      }
      p[codeAt] = static_cast<uint8_t>((raw ? raw[15] & 0xE0 : 0) | code);
    }

    if (rec.gps >= 0) {
      if (frame.has(Frame::kGpsTime)) {
        io::storeLE<double>(p + rec.gps, frame.gpsTime[i]);
      } else if (frame.has(Frame::kTime)) {
        io::storeLE<double>(p + rec.gps, frame.timestamp + double(frame.timeOffset[i]));
      }
    }
    if (rec.rgb >= 0 && rawRgb) std::copy_n(rawRgb->data.data() + i * 6, 6, p + rec.rgb);
    if (rawExtra) {
      std::copy_n(rawExtra->data.data() + i * extraBytes, extraBytes, p + rec.minSize);
    } else if (extraBytes == 2) {
      io::storeLE<uint16_t>(p + rec.minSize, frame.ring[i]);
    }
    if (i % kChunkPoints == kChunkPoints - 1 || i + 1 == n)
      sink.write(std::span<const uint8_t>(points.data(), (i % kChunkPoints + 1) * recordLength));
  }

  // Header: copy of the source's (or a fresh one), every count, offset and bound recomputed.
  uint8_t* h = header.data();
  std::copy_n("LASF", 4, h);
  if (!fromLas) {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    io::storeLE<uint16_t>(h + kCreationDay, static_cast<uint16_t>(utc.tm_yday + 1));
    io::storeLE<uint16_t>(h + kCreationYear, static_cast<uint16_t>(utc.tm_year + 1900));
    io::ByteWriter ids;
    ids.putFixedString("LidarBench", 32);
    ids.putFixedString(std::string("LidarBench ") + LB_VERSION, 32);
    std::copy(ids.bytes().begin(), ids.bytes().end(), h + kSystemId);
    io::storeLE<uint16_t>(h + kHeaderSize, static_cast<uint16_t>(header.size()));
  }
  h[kVersionMajor] = 1;
  h[kVersionMinor] = static_cast<uint8_t>(minor);
  io::storeLE<uint16_t>(h + kGlobalEncoding, globalEncoding);
  io::storeLE<uint32_t>(h + kPointOffset, static_cast<uint32_t>(pointOffset));
  io::storeLE<uint32_t>(h + kVlrCount, static_cast<uint32_t>(vlrs.size()));
  h[kPointFormat] = static_cast<uint8_t>(format);
  io::storeLE<uint16_t>(h + kRecordLength, static_cast<uint16_t>(recordLength));
  // Before 1.4 the legacy fields are the only counts (even for a 1.4 point format in an older header);
  // in 1.4 they must be 0 for formats 6–10.
  if (minor < 4 && n > UINT32_MAX) {
    throw Error(
        QCoreApplication::translate("lb::Las", "LAS 1.%1 holds at most 4294967295 points; this frame has %2")
            .arg(minor)
            .arg(n)
            .toStdString());
  }
  const bool legacyFits = (minor < 4 || format < 6) && n <= UINT32_MAX;
  io::storeLE<uint32_t>(h + kLegacyCount, legacyFits ? static_cast<uint32_t>(n) : 0);
  for (int k = 0; k < 5; ++k) {
    io::storeLE<uint32_t>(h + kLegacyByReturn + 4 * size_t(k),
                          legacyFits ? static_cast<uint32_t>(byReturn[k]) : 0);
  }
  for (int k = 0; k < 3; ++k) {
    io::storeLE<double>(h + kScale + 8 * size_t(k), scale[size_t(k)]);
    io::storeLE<double>(h + kOffset + 8 * size_t(k), offset[size_t(k)]);
    io::storeLE<double>(h + kMaxX + 16 * size_t(k), written.empty() ? 0.0 : written.hi[size_t(k)]);
    io::storeLE<double>(h + kMaxX + 16 * size_t(k) + 8, written.empty() ? 0.0 : written.lo[size_t(k)]);
  }
  const uint64_t pointsEnd = pointOffset + uint64_t(n) * recordLength;
  std::vector<io::LasVlr> evlrList;
  if (!evlrs.empty()) evlrList = io::parseLasRecords(evlrs, -1, true, frame.sourceName);
  evlrs.resize(evlrList.empty() ? 0 : evlrList.back().start + evlrList.back().size);  // whole records only
  if (minor >= 3) {
    uint64_t waveform = 0;
    // 1.3 knows one EVLR, the waveform data record; 1.4 points at the one with the waveform record id.
    for (const io::LasVlr& v : evlrList)
      if (v.info.recordId == kWaveformRecordId || minor == 3) {
        waveform = pointsEnd + v.start;
        break;
      }
    if (waveform == 0 && (globalEncoding & 0x4))
      waveform = io::loadLE<uint64_t>(h + kWaveformStart);  // external file
    io::storeLE<uint64_t>(h + kWaveformStart, waveform);
  }
  if (minor >= 4) {
    io::storeLE<uint64_t>(h + kEvlrStart, evlrList.empty() ? 0 : pointsEnd);
    io::storeLE<uint32_t>(h + kEvlrCount, static_cast<uint32_t>(evlrList.size()));
    io::storeLE<uint64_t>(h + kCount64, n);
    for (int k = 0; k < 15; ++k) io::storeLE<uint64_t>(h + kByReturn64 + 8 * size_t(k), byReturn[k]);
  }

  if (minor >= 3) sink.write(evlrs);
  sink.writeAt(0, header);
}

}  // namespace

std::vector<uint8_t> encodeLas(const Frame& frame, std::span<const uint32_t> labels,
                               const WriteOptions& options) {
  VectorSink sink;
  writeLas(frame, labels, options, sink);
  return std::move(sink.bytes);
}

namespace io {
void writeLasFile(const std::string& path, const Frame& frame, std::span<const uint32_t> labels,
                  const WriteOptions& options) {
  AtomicFileWriter out(path);
  FileSink sink(out);
  writeLas(frame, labels, options, sink);
  out.commit();
}
}  // namespace io

}  // namespace lb
