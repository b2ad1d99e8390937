// FrameAssembler: the hot path from data packets to frames (rules in decoder.h).
#include <QCoreApplication>
#include <QDebug>
#include <cmath>
#include <cstring>

#include "lidarbench/velodyne/decoder.h"
#include "velodyne/bytes.h"
#include "velodyne/decode_tables.h"

namespace lb::velodyne {
namespace {

QString q(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

// v.resize(size) without resize()'s element-by-element zero fill: copies from a block of zeros (memcpy).
template <class T>
void growTo(std::vector<T>& v, size_t size) {
  alignas(64) static const uint8_t zeros[65536] = {};
  constexpr size_t kChunk = sizeof zeros / sizeof(T);
  const T* z = reinterpret_cast<const T*>(zeros);
  while (v.size() < size) v.insert(v.end(), z, z + std::min(kChunk, size - v.size()));
}

// Per-point arrays of the frame in progress, written by index: every array's size() is `length` (the
// slots that may be written), cut to the point count when the frame is handed out. Buffers come back
// through FrameAssembler::recycle() with their capacity, so a steady stream allocates nothing.
struct FrameBuffers {
  std::vector<float> x, y, z, intensity, azimuth, time;
  std::vector<uint16_t> ring;
  std::vector<uint8_t> returnIndex;
  std::vector<PointSlot> pointSlots;
  size_t n = 0;       // points written
  size_t length = 0;  // size() of every array
  bool withSlots = false;

  // Lengthening steps within the capacity: growTo()'s zero fill then touches memory that is written right
  // after, instead of a separate pass over a cold buffer (only new buffers grow; recycled ones have room).
  static constexpr size_t kStep = 8192;

  template <class F>
  void each(F&& f) {
    f(x), f(y), f(z), f(intensity), f(azimuth), f(time), f(ring), f(returnIndex);
    if (withSlots) f(pointSlots);
  }
  size_t capacity() {
    size_t c = SIZE_MAX;
    each([&](auto& v) { c = std::min(c, v.capacity()); });
    return c;
  }
  // Room for `extra` more points.
  void ensure(size_t extra, size_t hint) {
    const size_t want = n + extra;
    if (want <= length) return;
    if (want > capacity()) {
      const size_t cap = std::max(hint, 2 * want);
      each([&](auto& v) { v.reserve(cap); });
    }
    length = std::min(capacity(), std::max(want, length + kStep));
    each([&](auto& v) { growTo(v, length); });
  }
  // Every array cut to the `n` points written.
  void trim() {
    each([&](auto& v) { v.resize(n); });
    length = n;
  }
  // Buffers made from a frame handed back: the common length of its arrays, nothing written yet.
  void adopt() {
    length = SIZE_MAX;
    each([&](auto& v) { length = std::min(length, v.size()); });
    each([&](auto& v) { v.resize(length); });
    n = 0;
  }
};

// Where the points of the current packet go: raw pointers into FrameBuffers, valid until the buffers
// change (a frame completes or they grow).
struct PointWriter {
  float *x = nullptr, *y = nullptr, *z = nullptr, *intensity = nullptr, *azimuth = nullptr, *time = nullptr;
  uint16_t* ring = nullptr;
  uint8_t* returnIndex = nullptr;
  PointSlot* slots = nullptr;
  size_t n = 0;
};

// Frames handed back through recycle() and kept for reuse (a live queue and its consumer hold a few).
constexpr size_t kSpareFrames = 3;

struct Pending {
  std::vector<uint8_t> payload;
  double hostTime = 0;
  int64_t sequence = 0;
};

// One block's 32 slots, computed without branches so the compiler can vectorise the loop; the emitting
// loop then keeps the points whose flag is 0 with branch-free stores. Flag bits: 1 no return (distance 0,
// which also sets 2), 2 below the minimum range, 4 beyond the maximum range.
enum SlotFlag : int { kKept = 0, kZeroBit = 1, kBelowBit = 2, kAboveBit = 4 };

struct BlockValues {
  alignas(32) float x[32], y[32], z[32], az[32], refl[32];
  alignas(32) int dist[32], flag[32];
};

// Built twice, for AVX2 and for the baseline, the loader picking one by the CPU (no FMA in either, so
// both give the same bits).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define LB_DECODE_CLONES [[gnu::target_clones("avx2", "default")]]
#else
#define LB_DECODE_CLONES
#endif
LB_DECODE_CLONES [[gnu::noinline]] void computeBlock(const uint8_t* q, const detail::SlotTables& t, int gap,
                                                     float ca, float sa, float blockDeg, float minRange,
                                                     float maxRange, BlockValues& v) {
  alignas(32) int reflectivity[32];
  for (int s = 0; s < 32; ++s) {
    uint16_t d;
    std::memcpy(&d, q + 3 * s, 2);  // little-endian on the wire and on the hosts we build for
    v.dist[s] = d;
    reflectivity[s] = q[3 * s + 2];
  }
  const float* dc = t.deltaCos.data() + gap * 32;
  const float* ds = t.deltaSin.data() + gap * 32;
  const float* dd = t.deltaDeg.data() + gap * 32;
  const float resolution = t.resolution;
  for (int s = 0; s < 32; ++s) {
    const float range = static_cast<float>(v.dist[s]) * resolution;
    // Beam angle = block azimuth + (interpolation + laser offset), by the angle sum.
    const float cosBeam = ca * dc[s] - sa * ds[s];
    const float sinBeam = sa * dc[s] + ca * ds[s];
    const float horizontal = range * t.cosEl[s];
    v.x[s] = horizontal * cosBeam;
    v.y[s] = -horizontal * sinBeam;
    v.z[s] = range * t.sinEl[s] + t.verticalOffset[s];
    v.refl[s] = static_cast<float>(reflectivity[s]);
    // Into [0, 360) with selects only (no branches: the loop stays vectorisable); a negative offset first,
    // so a value that rounds up to exactly 360 is then brought back to 0.
    float a = blockDeg + dd[s];
    a += 360.0f * static_cast<float>(a < 0.0f);
    a -= 360.0f * static_cast<float>(a >= 360.0f);
    v.az[s] = a;
    v.flag[s] = (v.dist[s] == 0 ? kZeroBit : 0) | (range < minRange ? kBelowBit : 0) |
                (range > maxRange ? kAboveBit : 0);
  }
}

// Writes slot s of `v`; the cursor advances only when the slot is kept, so the stores need no branch (a
// dropped slot is overwritten by the next one; the writer has room for a whole packet).
template <bool kSlots>
[[gnu::always_inline]] inline void put(PointWriter& o, const detail::SlotTables& t, const BlockValues& v,
                                       int s, float columnTime, uint32_t sequence, int block, uint8_t ret,
                                       bool keep) {
  const size_t n = o.n;
  o.x[n] = v.x[s];
  o.y[n] = v.y[s];
  o.z[n] = v.z[s];
  o.intensity[n] = v.refl[s];
  o.azimuth[n] = v.az[s];
  o.time[n] = columnTime + t.slotTimeS[s];
  o.ring[n] = t.ring[s];
  o.returnIndex[n] = ret;
  if (kSlots) o.slots[n] = PointSlot{sequence, static_cast<uint8_t>(block), static_cast<uint8_t>(s), ret, 0};
  o.n = n + (keep ? 1 : 0);
}
// Every slot of the block kept and no slots asked for: copied straight from the block.
inline void putAll(PointWriter& o, const detail::SlotTables& t, const BlockValues& v, float columnTime) {
  const size_t n = o.n;
  std::memcpy(o.x + n, v.x, sizeof v.x);
  std::memcpy(o.y + n, v.y, sizeof v.y);
  std::memcpy(o.z + n, v.z, sizeof v.z);
  std::memcpy(o.intensity + n, v.refl, sizeof v.refl);
  std::memcpy(o.azimuth + n, v.az, sizeof v.az);
  for (int s = 0; s < 32; ++s) o.time[n + s] = columnTime + t.slotTimeS[s];
  std::memcpy(o.ring + n, t.ring, sizeof t.ring);
  std::memset(o.returnIndex + n, 0, 32);
  o.n = n + 32;
}

// Where a column's points go when only their number matters (DecoderOptions::countOnly).
struct ScratchColumn {
  float x[64], y[64], z[64], intensity[64], azimuth[64], time[64];
  uint16_t ring[64];
  uint8_t returnIndex[64];
  PointWriter writer() { return {x, y, z, intensity, azimuth, time, ring, returnIndex, nullptr, 0}; }
};

// Adds the number of slots dropped per reason [zero, below, above] (a separate loop: incrementing counters
// indexed by the flag inside the emitting loop serialises it on the memory round trip).
inline int countFlags(const int* flag, int64_t (&counts)[3]) {
  int zero = 0, below = 0, above = 0;
  for (int s = 0; s < 32; ++s) {
    zero += flag[s] & kZeroBit;
    below += flag[s] == kBelowBit;
    above += flag[s] == kAboveBit;
  }
  counts[0] += zero;
  counts[1] += below;
  counts[2] += above;
  return zero + below + above;
}

}  // namespace

struct FrameAssembler::Impl {
  DecoderOptions options;
  std::string name;
  std::optional<Model> model;
  const detail::SlotTables* tables = nullptr;
  const float* cosTable = detail::cosTable();
  const float* sinTable = detail::sinTable();
  double cutCentideg = 0;
  float minRange = 0, maxRange = 0;

  // Detection buffer (only while the model is unknown).
  std::vector<Pending> pending;

  // Stream state.
  int64_t nextSequence = 0;
  int previousAzimuth = -1;
  uint32_t lastTimestamp = 0;
  bool haveTimestamp = false;
  double hourBaseUs = 0;
  int skipBlocksBefore = 0;
  bool resumed = false;
  std::optional<ReturnMode> lastMode;

  // Frame in progress.
  bool inFrame = false;
  int64_t frameIndex = 0;
  FrameBuffers buf;
  std::vector<FrameBuffers> spare;  // handed back by recycle(), at most kSpareFrames
  size_t hint = 4096;               // capacity of new buffers: the last frame's size and some
  PointWriter w;                    // into buf, while a packet is decoded
  ScratchColumn scratch;            // countOnly
  AssembledFrame meta;
  bool haveFirstPoint = false;
  double frameT0Us = 0;

  // Counters.
  int64_t dataPackets = 0, wrongSize = 0, badFlag = 0, badAzimuth = 0, badTimestamp = 0;
  int64_t points = 0, zeroDistance = 0, belowMin = 0, aboveMax = 0, singleEcho = 0, frames = 0;

  std::vector<std::string> warnings;
  bool warningsEnabled = true;
  bool warnedMode = false;

  void warn(const QString& text) {
    const std::string s = text.toStdString();
    for (const auto& w : warnings)
      if (w == s) return;
    warnings.push_back(s);
    if (warningsEnabled) qWarning().noquote() << text;
  }

  void setModel(Model m) {
    model = m;
    tables = &detail::slotTables(m);
  }

  void decide() {
    std::vector<std::span<const uint8_t>> spans;
    for (const Pending& p : pending) spans.emplace_back(p.payload);
    const ModelEvidence ev = inspectPackets(spans);
    const auto byPeriod = [&](int lasers) {
      if (lasers == 16) return ev.productModel == Model::Vlp16HiRes ? Model::Vlp16HiRes : Model::Vlp16;
      if (!ev.packetPeriodUs) return Model::Hdl32e;
      // Single-return periods 552.96 (HDL-32E) and 663.552 µs (VLP-32C); dual halves both.
      const bool dual = !pending.empty() && pending.front().payload[kReturnModeOffset] == 0x39;
      const double period = *ev.packetPeriodUs * (dual ? 2.0 : 1.0);
      return std::fabs(period - 552.96) < std::fabs(period - 663.552) ? Model::Hdl32e : Model::Vlp32c;
    };
    Model chosen = Model::Vlp16;
    if (ev.productModel) {
      chosen = *ev.productModel;
      if (ev.lasersFromData && *ev.lasersFromData != modelSpec(chosen).lasers) {
        const Model fromData = byPeriod(*ev.lasersFromData);
        warn(QCoreApplication::translate(
                 "lb::Velodyne",
                 "%1: the product byte says %2 but the data has %3 channels per firing; decoding as %4 "
                 "(--model overrides)")
                 .arg(q(name), q(modelSpec(chosen).displayName))
                 .arg(*ev.lasersFromData)
                 .arg(q(modelSpec(fromData).displayName)));
        chosen = fromData;
      }
    } else if (!pending.empty()) {
      chosen = ev.lasersFromData ? byPeriod(*ev.lasersFromData) : Model::Vlp16;
      warn(QCoreApplication::translate("lb::Velodyne",
                                       "%1: unknown product byte 0x%2; decoding as %3 (--model overrides)")
               .arg(q(name))
               .arg(pending.front().payload[kProductOffset], 2, 16, QLatin1Char('0'))
               .arg(q(modelSpec(chosen).displayName)));
    }
    setModel(chosen);
  }

  void flushPending(std::vector<AssembledFrame>& completed) {
    if (!model) decide();
    std::vector<Pending> held;
    held.swap(pending);
    for (const Pending& p : held) decodePacket(p.payload.data(), p.hostTime, p.sequence, completed);
  }

  void startFrame(int64_t sequence, int block, double deviceUs) {
    inFrame = true;
    if (!options.countOnly) {
      if (!spare.empty()) {
        buf = std::move(spare.back());
        spare.pop_back();
      } else {
        buf = FrameBuffers{};
      }
      buf.withSlots = options.keepSlots;
      openWriter();
    }
    meta = AssembledFrame{};
    meta.firstPacket = sequence;
    meta.lastPacket = sequence;
    meta.firstBlock = block;
    meta.firstDeviceTimeUs = deviceUs;
    meta.lastDeviceTimeUs = deviceUs;
    meta.frame.index = frameIndex;
    meta.frame.partial = frameIndex == 0 && !resumed;
    meta.frame.timestamp = 0;
    haveFirstPoint = false;
    ++frames;
  }

  // Room for one more packet's points (at most 12 × 32) and the writer pointed at it.
  void openWriter() {
    if (options.countOnly) return;
    buf.ensure(kBlocksPerPacket * 32, hint);
    w.x = buf.x.data(), w.y = buf.y.data(), w.z = buf.z.data();
    w.intensity = buf.intensity.data(), w.azimuth = buf.azimuth.data(), w.time = buf.time.data();
    w.ring = buf.ring.data(), w.returnIndex = buf.returnIndex.data();
    w.slots = buf.withSlots ? buf.pointSlots.data() : nullptr;
    w.n = buf.n;
  }
  void closeWriter() {
    if (!options.countOnly) buf.n = w.n;
  }

  AssembledFrame takeFrame() {
    closeWriter();
    AssembledFrame out = std::move(meta);
    Frame& f = out.frame;
    if (!options.countOnly) {
      buf.trim();
      hint = buf.n + buf.n / 8 + 64;
      f.x = std::move(buf.x);
      f.y = std::move(buf.y);
      f.z = std::move(buf.z);
      f.intensity = std::move(buf.intensity);
      f.azimuth = std::move(buf.azimuth);
      f.timeOffset = std::move(buf.time);
      f.ring = std::move(buf.ring);
      f.returnIndex = std::move(buf.returnIndex);
      if (options.keepSlots) out.pointSlots = std::move(buf.pointSlots);
      buf = FrameBuffers{};
      w = PointWriter{};
    }
    f.attributes = Frame::kIntensity | Frame::kRing | Frame::kAzimuth | Frame::kTime | Frame::kReturn;
    f.sourceName = name;
    inFrame = false;
    ++frameIndex;
    return out;
  }

  // A frame handed back: its arrays become the buffers of a later frame.
  void recycle(Frame&& f, std::vector<PointSlot>&& slots) {
    if (options.countOnly || spare.size() >= kSpareFrames) return;
    FrameBuffers b;
    b.x = std::move(f.x);
    b.y = std::move(f.y);
    b.z = std::move(f.z);
    b.intensity = std::move(f.intensity);
    b.azimuth = std::move(f.azimuth);
    b.time = std::move(f.timeOffset);
    b.ring = std::move(f.ring);
    b.returnIndex = std::move(f.returnIndex);
    b.pointSlots = std::move(slots);
    b.withSlots = options.keepSlots;
    b.adopt();
    spare.push_back(std::move(b));
  }

  bool crosses(int from, int to) const {
    const int step = (to - from + 36000) % 36000;
    if (step == 0 || step > 35000) return false;  // no motion, or a small step backwards (jitter, duplicate)
    double toCut = cutCentideg - from;            // in (-36000, 36000)
    if (toCut < 0) toCut += 36000.0;
    return toCut > 0 && toCut <= step;
  }

  ReturnMode packetMode(const uint8_t* p) const {
    if (auto m = returnModeFromByte(p[kReturnModeOffset])) return *m;
    // Unknown byte (old firmware leaves it 0): dual when every block pair shares its azimuth.
    for (int b = 0; b < kBlocksPerPacket; b += 2)
      if (getU16(p + b * kBlockSize + 2) != getU16(p + (b + 1) * kBlockSize + 2))
        return ReturnMode::Strongest;
    return ReturnMode::Dual;
  }

  // The frame's time origin is its first kept point.
  float columnTime(const BlockValues& v, double columnUs, double packetTs, double hostTime) {
    if (!haveFirstPoint) {
      int first = -1;
      for (int s = 0; s < 32 && first < 0; ++s)
        if (v.flag[s] == kKept) first = s;
      if (first < 0) return 0.0f;  // nothing kept in this block
      haveFirstPoint = true;
      frameT0Us = columnUs + tables->slotTimeUs[first];
      meta.frame.timestamp = hostTime + (frameT0Us - packetTs) * 1e-6;
    }
    return static_cast<float>((columnUs - frameT0Us) * 1e-6);
  }
  void countDrops(const int64_t (&flags)[3]) {
    zeroDistance += flags[0];
    belowMin += flags[1];
    aboveMax += flags[2];
  }

  void decodePacket(const uint8_t* p, double hostTime, int64_t sequence,
                    std::vector<AssembledFrame>& completed) {
    ++dataPackets;
    const ReturnMode mode = packetMode(p);
    lastMode = mode;
    if (!warnedMode && mode != ReturnMode::Dual && options.returns != ReturnMode::Strongest &&
        options.returns != mode) {
      warnedMode = true;
      warn(QCoreApplication::translate(
               "lb::Velodyne",
               "%1: the capture holds %2 returns only; decoding those (--return %3 needs a dual-return "
               "capture)")
               .arg(q(name), q(returnModeName(mode)), q(returnModeName(options.returns))));
    }
    // Device clock, unwrapped across the top of the hour.
    const uint32_t ts = getU32(p + kTimestampOffset);
    if (haveTimestamp && int64_t(ts) + kMicrosecondsPerHour / 2 < int64_t(lastTimestamp))
      hourBaseUs += kMicrosecondsPerHour;
    lastTimestamp = ts;
    haveTimestamp = true;
    const double packetTs = hourBaseUs + ts;

    const bool dual = mode == ReturnMode::Dual;
    const int columns = dual ? 6 : 12;
    const int blocksPerColumn = dual ? 2 : 1;
    int azimuth[12], gap[12];
    for (int c = 0; c < columns; ++c) azimuth[c] = getU16(p + c * blocksPerColumn * kBlockSize + 2);
    detail::columnGaps(azimuth, columns, tables->maxGap, gap);
    const double columnPeriod = tables->spec->blockPeriodUs();
    const int firstColumn = (skipBlocksBefore + blocksPerColumn - 1) / blocksPerColumn;
    skipBlocksBefore = 0;

    if (inFrame) openWriter();
    for (int c = firstColumn; c < columns; ++c) {
      const int firstBlockOfColumn = c * blocksPerColumn;
      const double columnTimeUs = c * columnPeriod;
      if (!inFrame) {
        startFrame(sequence, firstBlockOfColumn, packetTs + columnTimeUs);
      } else if (previousAzimuth >= 0 && crosses(previousAzimuth, azimuth[c])) {
        completed.push_back(takeFrame());
        startFrame(sequence, firstBlockOfColumn, packetTs + columnTimeUs);
      }
      previousAzimuth = azimuth[c];
      meta.lastPacket = sequence;
      meta.lastDeviceTimeUs = packetTs + columnTimeUs;
      meta.blocks += blocksPerColumn;
      PointWriter o = options.countOnly ? scratch.writer() : w;
      const size_t before = o.n;
      decodeColumn(o, p, c, dual, azimuth[c], gap[c], packetTs + columnTimeUs, packetTs, hostTime,
                   static_cast<uint32_t>(sequence));
      const auto added = static_cast<int64_t>(o.n - before);
      points += added;
      meta.points += added;
      if (!options.countOnly) w.n = o.n;
    }
    closeWriter();
  }

  void decodeColumn(PointWriter& out, const uint8_t* p, int c, bool dual, int azimuth, int gap,
                    double columnUs, double packetTs, double hostTime, uint32_t seq) {
    PointWriter o = out;  // a local the stores cannot alias, so its pointers stay in registers
    if (options.keepSlots && !options.countOnly)
      emitColumn<true>(o, p, c, dual, azimuth, gap, columnUs, packetTs, hostTime, seq);
    else
      emitColumn<false>(o, p, c, dual, azimuth, gap, columnUs, packetTs, hostTime, seq);
    out.n = o.n;
  }
  template <bool kSlots>
  [[gnu::always_inline]] inline void emitColumn(PointWriter& o, const uint8_t* p, int c, bool dual,
                                                int azimuth, int gap, double columnUs, double packetTs,
                                                double hostTime, uint32_t seq) {
    const float ca = cosTable[azimuth], sa = sinTable[azimuth],
                blockDeg = static_cast<float>(azimuth) * 0.01f;
    int64_t flags[3] = {0, 0, 0};
    constexpr bool withSlots = kSlots;
    if (!dual) {
      BlockValues v;
      computeBlock(p + c * kBlockSize + 4, *tables, gap, ca, sa, blockDeg, minRange, maxRange, v);
      const float t = columnTime(v, columnUs, packetTs, hostTime);
      const int dropped = countFlags(v.flag, flags);
      countDrops(flags);
      if (dropped == 0 && !withSlots) return putAll(o, *tables, v, t);  // dense block
      for (int s = 0; s < 32; ++s) put<kSlots>(o, *tables, v, s, t, seq, c, 0, v.flag[s] == kKept);
      return;
    }
    const int lastBlock = 2 * c, strongBlock = 2 * c + 1;
    BlockValues vl, vs;
    computeBlock(p + lastBlock * kBlockSize + 4, *tables, gap, ca, sa, blockDeg, minRange, maxRange, vl);
    computeBlock(p + strongBlock * kBlockSize + 4, *tables, gap, ca, sa, blockDeg, minRange, maxRange, vs);
    if (options.returns == ReturnMode::Last) {
      const float t = columnTime(vl, columnUs, packetTs, hostTime);
      const int dropped = countFlags(vl.flag, flags);
      countDrops(flags);
      if (dropped == 0 && !withSlots) return putAll(o, *tables, vl, t);
      for (int s = 0; s < 32; ++s) put<kSlots>(o, *tables, vl, s, t, seq, lastBlock, 0, vl.flag[s] == kKept);
      return;
    }
    if (options.returns == ReturnMode::Strongest) {
      // The odd block holds the strongest unless it is also the last (then the even block does): a
      // per-slot select, written as plain loops so they vectorise.
      BlockValues chosen;
      alignas(32) int useLast[32];
      for (int s = 0; s < 32; ++s)
        useLast[s] = (vl.dist[s] != 0) & ((vs.dist[s] == 0) | (vl.refl[s] > vs.refl[s]));
      const auto pick = [&](float* to, const float* a, const float* b) {
        for (int s = 0; s < 32; ++s) to[s] = useLast[s] ? a[s] : b[s];
      };
      pick(chosen.x, vl.x, vs.x);
      pick(chosen.y, vl.y, vs.y);
      pick(chosen.z, vl.z, vs.z);
      pick(chosen.az, vl.az, vs.az);
      pick(chosen.refl, vl.refl, vs.refl);
      for (int s = 0; s < 32; ++s) {
        chosen.dist[s] = useLast[s] ? vl.dist[s] : vs.dist[s];
        chosen.flag[s] = useLast[s] ? vl.flag[s] : vs.flag[s];
      }
      const float t = columnTime(chosen, columnUs, packetTs, hostTime);
      const int dropped = countFlags(chosen.flag, flags);
      countDrops(flags);
      if (dropped == 0 && !withSlots) return putAll(o, *tables, chosen, t);
      for (int s = 0; s < 32; ++s)
        put<kSlots>(o, *tables, chosen, s, t, seq, useLast[s] ? lastBlock : strongBlock, 0,
                    chosen.flag[s] == kKept);
      return;
    }
    // Both: the strongest (returnIndex 0) then the last (1) of each slot; one echo is kept once.
    BlockValues first;
    for (int s = 0; s < 32; ++s)
      first.flag[s] = (vs.flag[s] == kKept || vl.flag[s] == kKept) ? kKept : kZeroBit;
    const float t = columnTime(first, columnUs, packetTs, hostTime);
    countFlags(vs.flag, flags);
    alignas(32) int keepStrong[32], keepLast[32], lastFlag[32];
    int echoes = 0;
    for (int s = 0; s < 32; ++s) {  // flags first, in a loop of its own (vectorised), then the stores
      const int same = (vl.dist[s] == vs.dist[s]) & (vl.refl[s] == vs.refl[s]);
      const int echo = same & (vl.dist[s] != 0);
      echoes += echo;
      lastFlag[s] = echo ? int(kKept) : vl.flag[s];  // an echo kept once is not a drop
      keepStrong[s] = vs.flag[s] == kKept;
      keepLast[s] = (same == 0) & (vl.flag[s] == kKept);
    }
    for (int s = 0; s < 32; ++s) {
      put<kSlots>(o, *tables, vs, s, t, seq, strongBlock, 0, keepStrong[s]);
      put<kSlots>(o, *tables, vl, s, t, seq, lastBlock, 1, keepLast[s]);
    }
    countFlags(lastFlag, flags);
    singleEcho += echoes;
    countDrops(flags);
  }
};

FrameAssembler::FrameAssembler(DecoderOptions options, std::string streamName)
    : d_(std::make_unique<Impl>()) {
  d_->options = options;
  d_->name = std::move(streamName);
  d_->cutCentideg = options.cutAngleDeg * 100.0;
  d_->minRange = static_cast<float>(options.minRange);
  d_->maxRange = static_cast<float>(options.maxRange);
  if (options.model) d_->setModel(*options.model);
}

FrameAssembler::~FrameAssembler() = default;
FrameAssembler::FrameAssembler(FrameAssembler&&) noexcept = default;
FrameAssembler& FrameAssembler::operator=(FrameAssembler&&) noexcept = default;

void FrameAssembler::addPacket(std::span<const uint8_t> payload, double hostTime,
                               std::vector<AssembledFrame>& completed) {
  Impl& d = *d_;
  const int64_t sequence = d.nextSequence++;
  switch (checkDataPacket(payload)) {
    case PacketIssue::None:
      break;
    case PacketIssue::WrongSize:
      ++d.wrongSize;
      return;
    case PacketIssue::BadBlockFlag:
      ++d.badFlag;
      return;
    case PacketIssue::ImpossibleAzimuth:
      ++d.badAzimuth;
      return;
    case PacketIssue::ImpossibleTimestamp:
      ++d.badTimestamp;
      return;
  }
  if (!d.model) {
    d.pending.push_back(Pending{std::vector<uint8_t>(payload.begin(), payload.end()), hostTime, sequence});
    if (static_cast<int>(d.pending.size()) >= kDetectionPackets) d.flushPending(completed);
    return;
  }
  d.decodePacket(payload.data(), hostTime, sequence, completed);
}

std::vector<AssembledFrame> FrameAssembler::finish() {
  std::vector<AssembledFrame> out;
  if (!d_->pending.empty()) d_->flushPending(out);
  if (d_->inFrame) out.push_back(d_->takeFrame());
  return out;
}

void FrameAssembler::resumeAt(int64_t packetSequence, int firstBlock, int64_t frameIndex) {
  Impl& d = *d_;
  d.nextSequence = packetSequence;
  d.skipBlocksBefore = firstBlock;
  d.frameIndex = frameIndex;
  d.resumed = true;
  d.inFrame = false;
  d.previousAzimuth = -1;
  d.haveTimestamp = false;
  d.hourBaseUs = 0;
}

void FrameAssembler::reservePoints(size_t points) {
  d_->hint = std::max<size_t>(points, 64);
}

void FrameAssembler::recycle(Frame&& frame) {
  d_->recycle(std::move(frame), {});
}
void FrameAssembler::recycle(AssembledFrame&& frame) {
  d_->recycle(std::move(frame.frame), std::move(frame.pointSlots));
}

std::optional<Model> FrameAssembler::model() const {
  return d_->model;
}
std::optional<ReturnMode> FrameAssembler::captureReturnMode() const {
  return d_->lastMode;
}
int64_t FrameAssembler::packetsSeen() const {
  return d_->nextSequence;
}
const std::vector<std::string>& FrameAssembler::warnings() const {
  return d_->warnings;
}
void FrameAssembler::setWarningsEnabled(bool enabled) {
  d_->warningsEnabled = enabled;
}

Counters FrameAssembler::counters() const {
  const Impl& d = *d_;
  return {{"data_packets", d.dataPackets},
          {"malformed_wrong_size", d.wrongSize},
          {"malformed_bad_block_flag", d.badFlag},
          {"malformed_impossible_azimuth", d.badAzimuth},
          {"malformed_impossible_timestamp", d.badTimestamp},
          {"points", d.points},
          {"dropped_zero_distance", d.zeroDistance},
          {"dropped_below_min_range", d.belowMin},
          {"dropped_above_max_range", d.aboveMax},
          {"dual_single_echo", d.singleEcho}};
}

}  // namespace lb::velodyne
