// The real captures in tests/data/velodyne (oracle facts in tests/data/README.md) and the ScanParser JSON oracle.
#include <QFile>
#include <QtTest>
#include <cmath>
#include <cstdio>
#include <set>

#include "lidarbench/atomic_file.h"
#include "lidarbench/error.h"
#include "lidarbench/velodyne/capture.h"
#include "lidarbench/velodyne/packet_writer.h"
#include "synthetic_scan.h"
#include "test_support.h"

using namespace lb;
using namespace lb::velodyne;

namespace {

DecoderOptions noRangeFilter() {
  DecoderOptions o;
  o.minRange = 0.0;
  o.maxRange = 1000.0;
  return o;
}

// A minimal independent walker (classic pcap, Ethernet, IPv4/UDP) for the oracle checks.
struct RawPacket {
  std::vector<uint8_t> payload;
};
std::vector<RawPacket> dataPayloads(const std::string& path) {
  const std::vector<uint8_t> d = readFileBytes(path);
  std::vector<RawPacket> out;
  size_t off = 24;
  while (off + 16 <= d.size()) {
    const uint32_t incl =
        d[off + 8] | (d[off + 9] << 8) | (d[off + 10] << 16) | (uint32_t(d[off + 11]) << 24);
    off += 16;
    if (incl == 1248 && off + incl <= d.size())
      out.push_back({std::vector<uint8_t>(d.begin() + off + 42, d.begin() + off + incl)});
    off += incl;
  }
  return out;
}

struct OracleRecord {
  double time, distance, azimuth;
  int elevation, reflectivity;
};
// ScanParser's output is not JSON: '//' comment lines, '{', objects each followed by ',', '}'.
std::vector<OracleRecord> readScanParser(const std::string& path) {
  const std::string text = readFileText(path);
  std::vector<OracleRecord> out;
  size_t pos = 0;
  const auto field = [&](const std::string& obj, const char* key) {
    const size_t k = obj.find(std::string("\"") + key + "\"");
    if (k == std::string::npos) throw std::runtime_error(std::string("oracle: no ") + key);
    const size_t colon = obj.find(':', k);
    return std::strtod(obj.c_str() + colon + 1, nullptr);
  };
  // Skip the comment lines and the outer brace: objects are the inner {...}.
  pos = text.find('{');
  pos = text.find('{', pos + 1);
  while (pos != std::string::npos) {
    const size_t end = text.find('}', pos);
    const std::string obj = text.substr(pos, end - pos);
    out.push_back({field(obj, "time"), field(obj, "distance"), field(obj, "azimuth"),
                   static_cast<int>(field(obj, "elevation")), static_cast<int>(field(obj, "reflectivity"))});
    pos = text.find('{', end);
  }
  return out;
}

double roundTo6Significant(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return std::strtod(buf, nullptr);
}

void checkFrameInvariants(const Frame& f, const ModelSpec& spec) {
  f.checkConsistent();
  for (size_t i = 0; i < f.size(); ++i) {
    QVERIFY(f.ring[i] < spec.lasers);
    QVERIFY(f.azimuth[i] >= 0.0f && f.azimuth[i] < 360.0f);
    QVERIFY(std::isfinite(f.x[i]) && std::isfinite(f.y[i]) && std::isfinite(f.z[i]));
    if (i > 0) QVERIFY2(f.timeOffset[i] >= f.timeOffset[i - 1], "time offsets decrease within a frame");
  }
  if (!f.empty()) QCOMPARE(f.timeOffset[0], 0.0f);
}

// Hand-made captures for the link layers libpcap hands us.
void put32(std::vector<uint8_t>& v, uint32_t x) {
  for (int i = 0; i < 4; ++i) v.push_back(static_cast<uint8_t>(x >> (8 * i)));
}
void put16(std::vector<uint8_t>& v, uint16_t x) {
  v.push_back(static_cast<uint8_t>(x));
  v.push_back(static_cast<uint8_t>(x >> 8));
}
std::vector<uint8_t> classicPcap(uint32_t linkType, const std::vector<std::vector<uint8_t>>& frames) {
  std::vector<uint8_t> out;
  put32(out, 0xa1b2c3d4);
  put16(out, 2);
  put16(out, 4);
  put32(out, 0);
  put32(out, 0);
  put32(out, 65535);
  put32(out, linkType);
  uint32_t t = 0;
  for (const auto& f : frames) {
    put32(out, 1600000000);
    put32(out, t += 1327);
    put32(out, static_cast<uint32_t>(f.size()));
    put32(out, static_cast<uint32_t>(f.size()));
    out.insert(out.end(), f.begin(), f.end());
  }
  return out;
}
std::vector<uint8_t> pcapng(const std::vector<std::vector<uint8_t>>& ethernetFrames) {
  std::vector<uint8_t> out;
  // Section header block, interface description block (Ethernet, µs), one enhanced packet block each.
  put32(out, 0x0A0D0D0A);
  put32(out, 28);
  put32(out, 0x1A2B3C4D);
  put16(out, 1);
  put16(out, 0);
  put32(out, 0xFFFFFFFF);
  put32(out, 0xFFFFFFFF);
  put32(out, 28);
  put32(out, 1);
  put32(out, 20);
  put16(out, 1);
  put16(out, 0);
  put32(out, 65535);
  put32(out, 20);
  uint64_t t = 1600000000ull * 1000000ull;
  for (const auto& f : ethernetFrames) {
    const uint32_t padded = (static_cast<uint32_t>(f.size()) + 3) & ~3u;
    put32(out, 6);
    put32(out, 32 + padded);
    put32(out, 0);
    t += 1327;
    put32(out, static_cast<uint32_t>(t >> 32));
    put32(out, static_cast<uint32_t>(t));
    put32(out, static_cast<uint32_t>(f.size()));
    put32(out, static_cast<uint32_t>(f.size()));
    out.insert(out.end(), f.begin(), f.end());
    out.resize(out.size() + (padded - f.size()), 0);
    put32(out, 32 + padded);
  }
  return out;
}
std::vector<std::vector<uint8_t>> syntheticDataPayloads(int packets) {
  test::SyntheticScan scan;
  scan.startAzimuthDeg = 300;
  DataPacketWriter writer(Model::Vlp16, ReturnMode::Strongest);
  std::vector<std::vector<uint8_t>> out;
  for (int k = 0; static_cast<int>(out.size()) < packets; ++k)
    if (auto p = writer.add(scan.firing(k))) out.emplace_back(p->bytes.begin(), p->bytes.end());
  return out;
}
}  // namespace

class TestVelodyneCaptures : public QObject {
  Q_OBJECT

 private slots:
  void decodeEveryCapture_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("model");
    QTest::addColumn<int>("dataPackets");
    QTest::addColumn<int>("positionPackets");
    QTest::newRow("hdl32e") << "velodyne/hdl32e_example.pcap"
                            << "hdl32e" << 876 << 100;
    QTest::newRow("vlp16 one rotation") << "velodyne/vlp16_one_rotation.pcap"
                                        << "vlp16" << 84 << 0;
    QTest::newRow("vlp16 rust") << "velodyne/vlp16_rust_lidar_utils.pcap"
                                << "vlp16" << 84 << 16;
    QTest::newRow("vlp16 scanparser") << "velodyne/vlp16_scanparser.pcap"
                                      << "vlp16" << 41 << 36;
  }
  void decodeEveryCapture() {
    QFETCH(QString, file);
    QFETCH(QString, model);
    QFETCH(int, dataPackets);
    QFETCH(int, positionPackets);
    const std::string path = test::testData(file.toStdString());
    if (path.empty()) QFAIL("test data missing (tests/data)");
    VelodyneCapture cap(path, DecoderOptions{});
    QCOMPARE(QString::fromStdString(std::string(modelName(cap.model()))), model);
    QCOMPARE(counterValue(cap.counters(), "data_packets"), int64_t(dataPackets));
    QCOMPARE(counterValue(cap.counters(), "position_packets"), int64_t(positionPackets));
    QVERIFY(*cap.frameCount() >= 2);
    const auto sensor = cap.sensor();
    QVERIFY(sensor);
    QCOMPARE(int(sensor->elevationsDeg.size()), modelSpec(cap.model()).lasers);
    QVERIFY(std::is_sorted(sensor->elevationsDeg.begin(), sensor->elevationsDeg.end()));
    int64_t points = 0;
    for (int64_t i = 0; i < *cap.frameCount(); ++i) {
      const Frame f = cap.readFrame(i);
      QCOMPARE(f.index, i);
      QCOMPARE(f.partial, i == 0 || i == *cap.frameCount() - 1);
      QCOMPARE(int64_t(f.size()), cap.frames()[static_cast<size_t>(i)].points);
      checkFrameInvariants(f, modelSpec(cap.model()));
      points += static_cast<int64_t>(f.size());
    }
    QCOMPARE(points, counterValue(cap.counters(), "points"));
    QVERIFY(cap.nominalRate() > 4 && cap.nominalRate() < 21);
  }

  // README: 7 segments at block level, with these block and non-zero return counts.
  void hdl32eSegments() {
    const std::string path = test::testData("velodyne/hdl32e_example.pcap");
    if (path.empty()) QFAIL("test data missing (tests/data)");
    VelodyneCapture cap(path, noRangeFilter());
    const std::vector<int64_t> blocks = {746, 1851, 1851, 1851, 1851, 1852, 510};
    const std::vector<int64_t> nonZero = {16295, 43908, 44157, 44150, 44590, 44541, 14416};
    QCOMPARE(*cap.frameCount(), int64_t(7));
    for (size_t i = 0; i < 7; ++i) {
      QCOMPARE(cap.frames()[i].blocks, blocks[i]);
      QCOMPARE(cap.frames()[i].points, nonZero[i]);
    }
    QCOMPARE(counterValue(cap.counters(), "points"), int64_t(252057));
    QCOMPARE(counterValue(cap.counters(), "dropped_zero_distance"), int64_t(336384 - 252057));
    QCOMPARE(counterValue(cap.counters(), "nmea_sentences"), int64_t(100));
    QVERIFY(cap.warnings().empty());
    QVERIFY(std::fabs(cap.nominalRate() - 11.7) < 0.3);
    const auto& first = cap.positions().first;
    QVERIFY(first && first->fix);
    QCOMPARE(QString::fromStdString(first->nmea),
             QString("$GPRMC,220243,A,3708.5809,N,12139.7813,W,028.8,158.3,111212,013.8,E,D*03"));
    QCOMPARE(first->fix->hours, 22);
    QCOMPARE(first->fix->year, 2012);
    QVERIFY(std::fabs(*first->fix->latitudeDeg - (37 + 8.5809 / 60)) < 1e-9);
    QVERIFY(std::fabs(*first->fix->longitudeDeg + (121 + 39.7813 / 60)) < 1e-9);
    // Default filters (0.3 m – 200 m) only remove zero distances here (raw 1.31–103.36 m).
    VelodyneCapture filtered(path, DecoderOptions{});
    QCOMPARE(counterValue(filtered.counters(), "points"), int64_t(252057));
    // Each rotation holds every laser; rings follow elevation (z grows with ring at equal range).
    const Frame f = cap.readFrame(2);
    std::vector<double> meanSin(32, 0), count(32, 0);
    for (size_t i = 0; i < f.size(); ++i) {
      const double r = std::sqrt(double(f.x[i]) * f.x[i] + double(f.y[i]) * f.y[i] + double(f.z[i]) * f.z[i]);
      meanSin[f.ring[i]] += f.z[i] / r;
      count[f.ring[i]] += 1;
    }
    for (int r = 1; r < 32; ++r) QVERIFY(meanSin[r] / count[r] > meanSin[r - 1] / count[r - 1]);
  }

  void vlp16Segments_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("blocksBefore");
    QTest::addColumn<int>("blocksAfter");
    QTest::addColumn<int>("returnsBefore");
    QTest::addColumn<int>("returnsAfter");
    QTest::newRow("one rotation") << "velodyne/vlp16_one_rotation.pcap" << 316 << 692 << 9895 << 21735;
    QTest::newRow("rust") << "velodyne/vlp16_rust_lidar_utils.pcap" << 276 << 732 << 5602 << 13977;
  }
  void vlp16Segments() {
    QFETCH(QString, file);
    QFETCH(int, blocksBefore);
    QFETCH(int, blocksAfter);
    QFETCH(int, returnsBefore);
    QFETCH(int, returnsAfter);
    const std::string path = test::testData(file.toStdString());
    if (path.empty()) QFAIL("test data missing (tests/data)");
    VelodyneCapture cap(path, noRangeFilter());
    QCOMPARE(*cap.frameCount(), int64_t(2));
    QCOMPARE(cap.frames()[0].blocks, int64_t(blocksBefore));
    QCOMPARE(cap.frames()[1].blocks, int64_t(blocksAfter));
    QCOMPARE(cap.frames()[0].points, int64_t(returnsBefore));
    QCOMPARE(cap.frames()[1].points, int64_t(returnsAfter));
    // Ring = elevation rank: at (almost) the same azimuth, ring r sits higher than ring r-1.
    const Frame f = cap.readFrame(1);
    for (size_t i = 0; i < f.size(); ++i) {
      const double r = std::hypot(f.x[i], f.y[i]);
      const double elevation = std::atan2(f.z[i], r) * 180 / M_PI;
      const double nominal =
          modelSpec(Model::Vlp16).elevationDeg[modelSpec(Model::Vlp16).laserOfRing[f.ring[i]]];
      QVERIFY2(std::fabs(elevation - nominal) < 0.5,
               qPrintable(QString("elevation %1 vs %2").arg(elevation).arg(nominal)));
    }
  }

  // README anomaly: product byte 0x21 (HDL-32E) on VLP-16 data → warn once, decode as VLP-16.
  void hdlLabelledVlp16DecodesAsVlp16() {
    const std::string path = test::testData("velodyne/vlp16_rust_lidar_utils.pcap");
    if (path.empty()) QFAIL("test data missing (tests/data)");
    QTest::ignoreMessage(QtWarningMsg,
                         QRegularExpression("product byte says HDL-32E but the data has 16 channels"));
    VelodyneCapture cap(path, DecoderOptions{});
    QCOMPARE(cap.model(), Model::Vlp16);
    QCOMPARE(cap.warnings().size(), size_t(1));
    QVERIFY(QString::fromStdString(cap.warnings()[0]).contains("decoding as VLP-16"));
    QCOMPARE(counterValue(cap.counters(), "nmea_sentences"), int64_t(0));
    QCOMPARE(counterValue(cap.counters(), "points"), int64_t(19579));  // all non-zero returns are ≥ 2.43 m
    // --model wins over both the byte and the data.
    DecoderOptions forced;
    forced.model = Model::Hdl32e;
    VelodyneCapture asHdl(path, forced);
    QCOMPARE(asHdl.model(), Model::Hdl32e);
    QVERIFY(asHdl.warnings().empty());
  }

  void scanParserCounts() {
    const std::string path = test::testData("velodyne/vlp16_scanparser.pcap");
    if (path.empty()) QFAIL("test data missing (tests/data)");
    VelodyneCapture cap(path, DecoderOptions{});
    const Counters c = cap.counters();
    QCOMPARE(counterValue(c, "records"), int64_t(79));
    QCOMPARE(counterValue(c, "data_packets"), int64_t(41));
    QCOMPARE(counterValue(c, "position_packets"), int64_t(36));
    QCOMPARE(counterValue(c, "skipped_not_ipv4"), int64_t(1));   // the ARP frame
    QCOMPARE(counterValue(c, "skipped_truncated"), int64_t(1));  // record 78, 242 of 554 bytes
    QCOMPARE(cap.warnings().size(), size_t(1));
    QVERIFY(QString::fromStdString(cap.warnings()[0]).contains("cut short inside record 78"));
    QCOMPARE(counterValue(c, "points"), int64_t(15744));
    QCOMPARE(*cap.frameCount(), int64_t(2));        // crosses 0° once
    QCOMPARE(cap.positions().pps[2], int64_t(36));  // PPS locked
    QVERIFY(cap.positions().first->fix->valid);
    QCOMPARE(cap.positions().first->fix->minutes, 17);
    QVERIFY(std::fabs(cap.nominalRate() - 5.0) < 0.2);
  }

  // Point by point against ScanParser's decoded output. Tolerances: azimuth printed with %g like the oracle
  // equal to it except ≤ 12 records one unit off in the 6th digit (1e-4° below 100°), the frame's float
  // within 5e-5° of that double value; distance 1e-4 m; elevation and reflectivity
  // exact, time 1 µs against the manual's firing offsets (the oracle's own time has 6 digits: 10 ms).
  // The blind-sector trap: 62 records interpolated across the 279° field-of-view jump; ours use the
  // previous block step there instead, so they must differ and stay next to their block.
  void scanParserOracle() {
    const std::string pcap = test::testData("velodyne/vlp16_scanparser.pcap");
    const std::string json = test::testData("velodyne/vlp16_scanparser.json");
    if (pcap.empty() || json.empty()) QFAIL("test data missing (tests/data)");
    const std::vector<OracleRecord> oracle = readScanParser(json);
    QCOMPARE(oracle.size(), size_t(15744));
    const std::vector<RawPacket> raw = dataPayloads(pcap);
    QCOMPARE(raw.size(), size_t(41));

    VelodyneCapture cap(pcap, DecoderOptions{});
    const ModelSpec& spec = modelSpec(Model::Vlp16);
    size_t k = 0;
    int trapped = 0, slightlyOff = 0;
    for (int64_t fi = 0; fi < *cap.frameCount(); ++fi) {
      std::vector<PointSlot> pointSlots;
      const Frame f = cap.readFrame(fi, pointSlots);
      QCOMPARE(pointSlots.size(), f.size());
      double firstExpectedUs = 0;
      for (size_t i = 0; i < f.size(); ++i, ++k) {
        const OracleRecord& o = oracle[k];
        const PointSlot& s = pointSlots[i];
        // Same order: pcap order, block, slot.
        QCOMPARE(int(s.packet), int(k / 384));
        QCOMPARE(int(s.block), int((k % 384) / 32));
        QCOMPARE(int(s.channel), int(k % 32));
        QCOMPARE(f.intensity[i], float(o.reflectivity));
        const int laser = s.channel % 16;
        QCOMPARE(int(spec.elevationDeg[static_cast<size_t>(laser)]), o.elevation);
        QCOMPARE(int(spec.laserOfRing[f.ring[i]]), laser);
        const double vz = spec.verticalOffsetM[static_cast<size_t>(laser)];
        const double range =
            std::sqrt(double(f.x[i]) * f.x[i] + double(f.y[i]) * f.y[i] + (f.z[i] - vz) * (f.z[i] - vz));
        QVERIFY2(std::fabs(range - o.distance) < 1e-4,
                 qPrintable(QString("distance %1 vs %2").arg(range).arg(o.distance)));
        // Time: packet timestamp + 55.296 µs × (2·block + sequence) + 2.304 µs × laser.
        const auto& p = raw[s.packet].payload;
        const double ts = p[1200] | (p[1201] << 8) | (p[1202] << 16) | (uint32_t(p[1203]) << 24);
        const double expectedUs = ts + 55.296 * (2 * s.block + s.channel / 16) + 2.304 * laser;
        if (i == 0) firstExpectedUs = expectedUs;
        QVERIFY(std::fabs((expectedUs - firstExpectedUs) * 1e-6 - f.timeOffset[i]) < 1e-6);
        QVERIFY(std::fabs(o.time - expectedUs) <= 5000.0);
        const bool trap = (s.packet == 1 && s.block == 5 && s.channel >= 1) ||
                          (s.packet == 35 && s.block == 6 && s.channel >= 1);
        const double ours = f.azimuth[i];
        if (trap) {
          ++trapped;
          QVERIFY(o.azimuth > 46.0 && o.azimuth < 268.0);  // inside the blind sector
          const double blockAz = (p[s.block * 100 + 2] | (p[s.block * 100 + 3] << 8)) / 100.0;
          QVERIFY2(ours >= blockAz && ours < blockAz + 0.25,
                   qPrintable(QString("trap azimuth %1").arg(ours)));
          continue;
        }
        // The rule of the README (block azimuth + gap to the next block × firing time / 110.592 µs, the last
        // block reusing the previous gap) evaluated in double the way ScanParser orders it (degrees); printed
        // with %g it must give the oracle's text (≤ 12 records one unit off in the 6th digit, as the README
        // allows). The decoder's float azimuth must lie within 5e-5° of it — and so within 1e-4° of the
        // oracle's value up to the oracle's own printing precision.
        const auto blockDeg = [&](int b) { return double(p[b * 100 + 2] | (p[b * 100 + 3] << 8)) / 100.0; };
        const int b = s.block;
        const auto gapAfter = [&](int from) {
          double next = blockDeg(from + 1);
          if (next < blockDeg(from)) next += 360;
          return next - blockDeg(from);
        };
        const double gap = b < 11 ? gapAfter(b) : gapAfter(10);
        double rule = blockDeg(b) + gap * (55.296 * (s.channel / 16) + 2.304 * laser) / (2 * 55.296);
        if (rule >= 360) rule -= 360;
        QVERIFY2(std::fabs(ours - rule) < 5e-5,
                 qPrintable(QString("frame %1 vs rule %2").arg(ours, 0, 'f', 6).arg(rule, 0, 'f', 6)));
        const double printed = roundTo6Significant(rule);
        const double unit = std::pow(10.0, std::floor(std::log10(std::fabs(o.azimuth))) - 5);
        if (printed != o.azimuth) ++slightlyOff;
        QVERIFY2(
            std::fabs(printed - o.azimuth) <= unit * 1.001,
            qPrintable(
                QString("record %1: azimuth %2 vs oracle %3").arg(k).arg(rule, 0, 'f', 6).arg(o.azimuth)));
        QVERIFY(std::fabs(ours - o.azimuth) <= 1e-4 + unit / 2);
      }
    }
    QCOMPARE(k, oracle.size());
    QCOMPARE(trapped, 62);
    QVERIFY2(slightlyOff <= 12, qPrintable(QString("%1 azimuths differ in the 6th digit").arg(slightlyOff)));
    qInfo("%d of %zu azimuths differ from the oracle in the 6th significant digit", slightlyOff,
          oracle.size());
  }

  void linkLayersAndSkippedPackets() {
    const auto payloads = syntheticDataPayloads(84);  // 401° from 300°: 2 frames
    const Ipv4Endpoint sensor{{192, 168, 1, 201}, 2368}, broadcast{{255, 255, 255, 255}, 2368};
    std::vector<std::vector<uint8_t>> ethernet, cooked, cooked2, raw, vlan;
    for (const auto& p : payloads) {
      const auto e = ethernetUdpFrame(p, sensor, broadcast);
      ethernet.push_back(e);
      std::vector<uint8_t> ip(e.begin() + 14, e.end());
      raw.push_back(ip);
      std::vector<uint8_t> sll(16, 0);
      sll[14] = 0x08;  // protocol 0x0800 (big-endian)
      sll.insert(sll.end(), ip.begin(), ip.end());
      cooked.push_back(sll);
      std::vector<uint8_t> sll2(20, 0);
      sll2[0] = 0x08;
      sll2.insert(sll2.end(), ip.begin(), ip.end());
      cooked2.push_back(sll2);
      std::vector<uint8_t> tagged(e.begin(), e.begin() + 12);
      for (uint8_t b : {0x81, 0x00, 0x00, 0x05}) tagged.push_back(b);
      tagged.insert(tagged.end(), e.begin() + 12, e.end());
      vlan.push_back(tagged);
    }
    VelodyneCapture reference(classicPcap(1, ethernet), "ethernet", DecoderOptions{});
    QCOMPARE(*reference.frameCount(), int64_t(2));
    const std::vector<std::pair<uint32_t, std::vector<std::vector<uint8_t>>*>> variants = {
        {113, &cooked}, {276, &cooked2}, {101, &raw}, {1, &vlan}};
    for (const auto& [link, frames] : variants) {
      const auto bytes = classicPcap(link, *frames);
      VelodyneCapture cap(bytes, "link " + std::to_string(link), DecoderOptions{});
      QCOMPARE(counterValue(cap.counters(), "data_packets"), int64_t(84));
      QCOMPARE(*cap.frameCount(), int64_t(2));
      QCOMPARE(cap.readFrame(1).x, reference.readFrame(1).x);
    }
    const auto ng = pcapng(ethernet);
    VelodyneCapture fromNg(ng, "pcapng", DecoderOptions{});
    QCOMPARE(*fromNg.frameCount(), int64_t(2));
    QCOMPARE(fromNg.readFrame(1).x, reference.readFrame(1).x);
    QCOMPARE(fromNg.readFrame(0).x, reference.readFrame(0).x);

    // Fragments, other protocols and ports are skipped and counted; frames do not change.
    std::vector<std::vector<uint8_t>> mixed;
    for (size_t i = 0; i < ethernet.size(); ++i) {
      mixed.push_back(ethernet[i]);
      std::vector<uint8_t> f = ethernet[i];
      switch (i % 6) {
        case 0:
          f[14 + 6] |= 0x20;
          break;  // IPv4 more-fragments flag
        case 1:
          f[14 + 9] = 6;
          break;  // TCP
        case 2:
          f[12] = 0x86, f[13] = 0xDD;
          break;  // IPv6 ethertype
        case 3:
          f[14 + 20 + 2] = 0x1F, f[14 + 20 + 3] = 0x90;
          break;  // UDP port 8080
        case 4:
          f.resize(600);
          break;  // cut short
        case 5:
          f = ethernetUdpFrame(makePositionPacket(1e6, 1'600'000'000'000'000), {{192, 168, 1, 201}, 8308},
                               {{255, 255, 255, 255}, 8308});
      }
      mixed.push_back(f);
    }
    VelodyneCapture noisy(classicPcap(1, mixed), "noisy", DecoderOptions{});
    const Counters c = noisy.counters();
    QCOMPARE(counterValue(c, "records"), int64_t(168));
    QCOMPARE(counterValue(c, "data_packets"), int64_t(84));
    QCOMPARE(counterValue(c, "skipped_ip_fragment"), int64_t(14));
    QCOMPARE(counterValue(c, "skipped_not_udp"), int64_t(14));
    QCOMPARE(counterValue(c, "skipped_not_ipv4"), int64_t(14));
    QCOMPARE(counterValue(c, "skipped_other_port"), int64_t(14));
    QCOMPARE(counterValue(c, "skipped_truncated"), int64_t(14));
    QCOMPARE(counterValue(c, "position_packets"), int64_t(14));
    QCOMPARE(counterValue(c, "nmea_sentences"), int64_t(14));
    QCOMPARE(noisy.readFrame(1).x, reference.readFrame(1).x);
    // An unsupported link type is refused by name, not misread.
    QString what;
    try {
      VelodyneCapture usb(classicPcap(189, ethernet), "usb.pcap", DecoderOptions{});
    } catch (const lb::Error& e) {
      what = e.what();
    }
    QVERIFY2(what.contains("usb.pcap") && what.contains("link type 189"), qPrintable(what));
  }

  void badFilesGiveOneClearError_data() {
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("message");
    QTest::newRow("not pcap") << QByteArray("hello world, not a capture at all") << "not a readable pcap";
    QTest::newRow("header only") << QByteArray(reinterpret_cast<const char*>(classicPcap(1, {}).data()), 24)
                                 << "no Velodyne data packets";
    const auto noVelodyne = classicPcap(1, {ethernetUdpFrame(std::vector<uint8_t>(50, 1), {}, {})});
    QTest::newRow("no velodyne") << QByteArray(reinterpret_cast<const char*>(noVelodyne.data()),
                                               qsizetype(noVelodyne.size()))
                                 << "no Velodyne data packets";
  }
  void badFilesGiveOneClearError() {
    QFETCH(QByteArray, bytes);
    QFETCH(QString, message);
    const std::vector<uint8_t> v(bytes.begin(), bytes.end());
    QString what;
    try {
      VelodyneCapture cap(v, "bad.pcap", DecoderOptions{});
    } catch (const lb::Error& e) {
      what = e.what();
    }
    QVERIFY2(what.startsWith("bad.pcap: ") && what.contains(message), qPrintable(what));
  }

  void randomAccessMatchesSequential() {
    const std::string path = test::testData("velodyne/hdl32e_example.pcap");
    if (path.empty()) QFAIL("test data missing (tests/data)");
    VelodyneCapture cap(path, DecoderOptions{});
    const Frame a = cap.readFrame(4), b = cap.readFrame(1), c = cap.readFrame(4);
    QCOMPARE(a.x, c.x);
    QCOMPARE(a.timeOffset, c.timeOffset);
    QVERIFY(a.x != b.x);
    QVERIFY(a.timestamp > b.timestamp);
    QVERIFY(std::fabs(a.timestamp - cap.frames()[4].timestamp) < 1e-9);
    bool threw = false;
    try {
      cap.readFrame(7);
    } catch (const lb::Error& e) {
      threw = QString(e.what()).contains("frame 7 does not exist");
    }
    QVERIFY(threw);
  }

  void cutAngleMovesTheSplit() {
    const std::string path = test::testData("velodyne/hdl32e_example.pcap");
    if (path.empty()) QFAIL("test data missing (tests/data)");
    DecoderOptions o = noRangeFilter();
    o.cutAngleDeg = 180.0;
    VelodyneCapture cap(path, o);
    QVERIFY(*cap.frameCount() >= 6);
    const Frame f = cap.readFrame(2);
    // A complete rotation from 180° to 180°: its first points are just past the cut.
    QVERIFY(f.azimuth.front() >= 180.0f && f.azimuth.front() < 181.0f);
    QVERIFY(f.azimuth.back() < 180.5f && f.azimuth.back() > 179.0f);
  }

  void returnModeOnSingleCaptureWarns() {
    const std::string path = test::testData("velodyne/vlp16_one_rotation.pcap");
    if (path.empty()) QFAIL("test data missing (tests/data)");
    DecoderOptions o;
    o.returns = ReturnMode::Dual;
    QTest::ignoreMessage(QtWarningMsg, QRegularExpression("holds strongest returns only"));
    VelodyneCapture cap(path, o);
    QCOMPARE(counterValue(cap.counters(), "points"), int64_t(31630));
  }
};

QTEST_GUILESS_MAIN(TestVelodyneCaptures)
#include "test_velodyne_captures.moc"
