// The bad-input matrix (issue 9; README "Reliability"): lidarbench-cli on malformed files of every kind,
// label files, YAML, CLI arguments and UDP from an unexpected sender. Each case checks the exit code (1 bad
// input, 2 bad usage), one line on stderr naming the file (or option), and that nothing was written.
// Every run happens under RLIMIT_AS, so a header claiming 2^40 points cannot allocate its way through.
#include <sys/resource.h>

#include <QDir>
#include <QDirIterator>
#include <QHostAddress>
#include <QProcess>
#include <QTemporaryDir>
#include <QUdpSocket>
#include <QtTest>
#include <cstring>
#include <functional>
#include <thread>

#include "../io/bag_test_util.h"
#include "bag/cdr.h"
#include "bag/ros_messages.h"
#include "lidarbench/atomic_file.h"
#include "lidarbench/io/bag.h"
#include "lidarbench/io/formats.h"
#include "lidarbench/velodyne/packet_writer.h"
#include "test_support.h"

using namespace lb;

namespace {

constexpr rlim_t kAddressSpaceLimit = rlim_t(6) << 30;  // 6 GiB of address space for the whole CLI

using Bytes = std::vector<uint8_t>;

Bytes bytesOf(std::string_view s) {
  return Bytes(s.begin(), s.end());
}

Frame smallFrame() {
  Frame f;
  f.attributes = Frame::kIntensity;
  for (int i = 0; i < 50; ++i) f.push(float(i) * 0.1f, float(i % 7), 0.25f, float(i));
  return f;
}

void put32(Bytes& b, size_t at, uint32_t v) {
  std::memcpy(b.data() + at, &v, 4);
}
void put64(Bytes& b, size_t at, uint64_t v) {
  std::memcpy(b.data() + at, &v, 8);
}

// A valid LAS of ours with its point counts replaced by `count` (legacy 32-bit and, in 1.4, 64-bit).
Bytes lasClaiming(uint64_t count) {
  Bytes b = encodeLas(smallFrame(), {});
  put32(b, 107, count > 0xFFFFFFFFu ? 0u : static_cast<uint32_t>(count));  // 1.4: 0 when it does not fit
  if (b[25] >= 4) put64(b, 247, count);
  return b;
}

Bytes pcapHeader() {
  Bytes b(24, 0);
  put32(b, 0, 0xA1B2C3D4u);
  b[4] = 2, b[6] = 4;   // version 2.4
  put32(b, 16, 65535);  // snaplen
  put32(b, 20, 1);      // Ethernet
  return b;
}

Bytes pcapHugeRecord() {
  Bytes b = pcapHeader();
  Bytes rec(16, 0);
  put32(rec, 8, 0x7FFFFFFFu);  // incl_len: 2 GiB
  put32(rec, 12, 0x7FFFFFFFu);
  b.insert(b.end(), rec.begin(), rec.end());
  b.resize(b.size() + 64, 0);
  return b;
}

struct Case {
  const char* kind;                    // input kind (README table column)
  const char* name;                    // malformed case
  std::map<std::string, Bytes> files;  // relative path → content, created before the run
  QStringList args;                    // @T@ = the temporary directory
  int exitCode;                        // 1 bad input, 2 bad usage
  QString names;                       // the message must contain this (the file or the option)
};

// ROS 2 bags: a rosbag2 sqlite3 file with one message on `topic` of `type`, as bytes.
Bytes db3With(const std::string& topic, const std::string& type, const Bytes& message) {
  QTemporaryDir dir;
  const std::string path = dir.filePath("b.db3").toStdString();
  test::writeDb3(path, {{topic, type}}, {{0, 1000, message}});
  return readFileBytes(path);
}

// An MCAP of ours (zstd chunk, CRC) with one byte of its chunk flipped.
Bytes corruptMcap() {
  QTemporaryDir dir;
  const std::string path = dir.filePath("c.mcap").toStdString();
  McapWriter w(path);
  Frame f = smallFrame();
  f.attributes |= Frame::kRing | Frame::kAzimuth | Frame::kTime | Frame::kReturn;
  w.writePointCloud("/points", f);
  w.close();
  Bytes b = readFileBytes(path);
  b[120] ^= 0x5A;  // past the header record (39 bytes) and the chunk's fields (53): its zstd frame
  return b;
}

std::vector<Case> bagCases() {
  Bytes realDb3 = readFileBytes(test::testData("rosbag2/vls128/1614315746471294674_0.db3"));
  realDb3.resize(realDb3.size() / 2);
  bag::CdrWriter scan;
  scan.i32(1);
  scan.u32(0);
  scan.string("velodyne");
  scan.u32(0x40000000);  // 2^30 packets in a few bytes
  Frame f = smallFrame();
  f.attributes |= Frame::kRing | Frame::kAzimuth | Frame::kTime | Frame::kReturn;
  Bytes shortCloud = bag::encodePointCloud2(f, {1, 0}, "lidar");
  {
    // data shorter than row_step × height: its length field (before data and is_dense) and bytes cut by 100.
    const size_t dataSize = f.size() * 27, lengthAt = shortCloud.size() - 1 - dataSize - 4;
    const uint32_t shorter = uint32_t(dataSize - 100);
    std::memcpy(shortCloud.data() + lengthAt, &shorter, 4);
    shortCloud.erase(shortCloud.end() - 101, shortCloud.end() - 1);
  }
  const QStringList convert = {"convert", "bag:@T@/b.db3", "@T@/out"};
  return {
      {"ROS 2 bag", "truncated db3", {{"b.db3", realDb3}}, convert, 1, "b.db3"},
      {"ROS 2 bag",
       "corrupt MCAP chunk",
       {{"c.mcap", corruptMcap()}},
       {"convert", "@T@/c.mcap", "@T@/out"},
       1,
       "c.mcap: topic /points, message 0"},
      {"ROS 2 bag",
       "CDR sequence length past the buffer",
       {{"b.db3", db3With("/packets", bag::kVelodyneScanType, scan.take())}},
       convert,
       1,
       "b.db3: topic /packets, message 0"},
      {"ROS 2 bag",
       "PointCloud2 data shorter than row_step × height",
       {{"b.db3", db3With("/cloud", bag::kPointCloud2Type, shortCloud)}},
       convert,
       1,
       "b.db3: topic /cloud, message 0"},
      {"ROS 2 bag",
       "topic of an unsupported type",
       {{"b.db3", db3With("/chatter", "std_msgs/msg/String", Bytes(12, 0))}},
       convert,
       1,
       "std_msgs/msg/String"},
      {"ROS 2 bag",
       "unknown bag: key",
       {{"b.db3", realDb3}},
       {"convert", "bag:@T@/b.db3?topik=/x", "@T@/out"},
       2,
       "topik"},
  };
}

std::string datasetPcd() {
  return std::string("ds/frames/frame_000000.pcd");
}

std::vector<Case> cases() {
  const Frame f = smallFrame();
  const Bytes pcd = encodePcd(f, {}, true);
  const Bytes labels(4 * f.size(), 0);
  const std::string hugePcd =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1099511627776\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1099511627776\nDATA binary\n" +
      std::string(120, '\0');
  const std::string hugePly =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1099511627776\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n" +
      std::string(120, '\0');
  Bytes truncatedLas = encodeLas(f, {});
  truncatedLas.resize(truncatedLas.size() - 37);
  Bytes badLasSignature = encodeLas(f, {});
  std::memcpy(badLasSignature.data(), "LASX", 4);
  Bytes labelShort(labels.begin(), labels.end() - 4), labelOdd(labels.begin(), labels.end() - 2);
  Bytes badPcapMagic = pcapHeader();
  put32(badPcapMagic, 0, 0x12345678u);

  auto dataset = [&](std::map<std::string, Bytes> extra) {
    extra.emplace(datasetPcd(), pcd);
    return extra;
  };
  const QStringList convertDs{"convert", "@T@/ds", "@T@/out"};
  auto convertFile = [](const char* file) {
    return QStringList{"convert", QString("@T@/") + file, "@T@/out.ply"};
  };

  std::vector<Case> c = {
      {"PCD", "empty file", {{"in.pcd", {}}}, convertFile("in.pcd"), 1, "in.pcd"},
      {"PCD",
       "WIDTH/POINTS 2^40 (header count beyond the file)",
       {{"in.pcd", bytesOf(hugePcd)}},
       convertFile("in.pcd"),
       1,
       "in.pcd"},
      {"PCD",
       "unknown TYPE",
       {{"in.pcd", bytesOf("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE Q Q Q\nCOUNT 1 1 1\n"
                           "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n")}},
       convertFile("in.pcd"),
       1,
       "in.pcd"},
      {"PCD",
       "non-numeric ascii value",
       {{"in.pcd", bytesOf("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                           "COUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA "
                           "ascii\n1 2 3\n4 five 6\n")}},
       convertFile("in.pcd"),
       1,
       "in.pcd"},
      {"PCD",
       "binary_compressed sizes past the end",
       {{"in.pcd",
         [] {
           Bytes b = bytesOf(
               "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 1\n"
               "POINTS 4\nDATA binary_compressed\n");
           Bytes sizes(8, 0xFF);
           b.insert(b.end(), sizes.begin(), sizes.end());
           return b;
         }()}},
       convertFile("in.pcd"),
       1,
       "in.pcd"},
      {"PLY", "element vertex 2^40", {{"in.ply", bytesOf(hugePly)}}, convertFile("in.ply"), 1, "in.ply"},
      {"PLY",
       "no end_header",
       {{"in.ply", bytesOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n")}},
       convertFile("in.ply"),
       1,
       "in.ply"},
      {"PLY",
       "truncated binary body",
       {{"in.ply",
         bytesOf("ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\nproperty float "
                 "y\nproperty float z\nend_header\n12345")}},
       convertFile("in.ply"),
       1,
       "in.ply"},
      {"LAS", "bad signature", {{"in.las", badLasSignature}}, convertFile("in.las"), 1, "in.las"},
      {"LAS",
       "point count 2^40",
       {{"in.las", lasClaiming(uint64_t(1) << 40)}},
       convertFile("in.las"),
       1,
       "in.las"},
      {"LAS", "truncated point records", {{"in.las", truncatedLas}}, convertFile("in.las"), 1, "in.las"},
      {"LAS", "LAZ (compressed)", {{"in.laz", bytesOf("LASF")}}, convertFile("in.laz"), 1, "in.laz"},
      {"CSV/XYZ",
       "text in a number column",
       {{"in.csv", bytesOf("x,y,z\n1,2,3\n4,five,6\n")}},
       convertFile("in.csv"),
       1,
       "in.csv"},
      {"CSV/XYZ",
       "NaN coordinate",
       {{"in.xyz", bytesOf("1 2 3\n4 nan 6\n")}},
       convertFile("in.xyz"),
       1,
       "in.xyz"},
      {"CSV/XYZ",
       "no numeric rows",
       {{"in.txt", bytesOf("hello world\n")}},
       convertFile("in.txt"),
       1,
       "in.txt"},
      {"KITTI bin",
       "size not a multiple of 16",
       {{"in.bin", Bytes(17, 1)}},
       convertFile("in.bin"),
       1,
       "in.bin"},
      {"KITTI bin", "empty file", {{"in.bin", {}}}, convertFile("in.bin"), 1, "in.bin"},
      {"pcap", "bad magic", {{"in.pcap", badPcapMagic}}, {"convert", "@T@/in.pcap", "@T@/out"}, 1, "in.pcap"},
      {"pcap",
       "record claiming 2 GiB",
       {{"in.pcap", pcapHugeRecord()}},
       {"convert", "@T@/in.pcap", "@T@/out"},
       1,
       "in.pcap: record 0 is damaged"},
      {"pcap",
       "no Velodyne packets",
       {{"in.pcap", pcapHeader()}},
       {"convert", "@T@/in.pcap", "@T@/out"},
       1,
       "in.pcap"},
      {".label", "one point short", dataset({{"ds/labels/frame_000000.label", labelShort}}), convertDs, 1,
       "frame_000000.label"},
      {".label", "size not a multiple of 4", dataset({{"ds/labels/frame_000000.label", labelOdd}}), convertDs,
       1, "frame_000000.label"},
      {"objects YAML", "invalid YAML",
       dataset({{"ds/objects/frame_000000.yaml", bytesOf("objects: [ {id: 1,")}}), convertDs, 1,
       "frame_000000.yaml"},
      {"objects YAML", "unknown class",
       dataset({{"ds/objects/frame_000000.yaml", bytesOf("objects:\n  - {id: 1, class: dragon, centroid: "
                                                         "[0,0,0], min: [0,0,0], max: [1,1,1], yaw: 0}\n")}}),
       convertDs, 1, "frame_000000.yaml"},
      {"objects YAML", "min above max",
       dataset({{"ds/objects/frame_000000.yaml", bytesOf("objects:\n  - {id: 1, class: ground, centroid: "
                                                         "[0,0,0], min: [2,0,0], max: [1,1,1], yaw: 0}\n")}}),
       convertDs, 1, "frame_000000.yaml"},
      {"class table", "duplicate id",
       dataset({{"ds/classes.yaml", bytesOf("classes:\n  - {id: 0, name: a, color: \"#000000\"}\n"
                                            "  - {id: 0, name: b, color: \"#ffffff\"}\n")}}),
       convertDs, 1, "classes.yaml"},
      {"class table", "bad colour",
       dataset({{"ds/classes.yaml", bytesOf("classes:\n  - {id: 0, name: a, color: \"#zz\"}\n")}}), convertDs,
       1, "classes.yaml"},
      {"sensor YAML", "pose value not a number",
       dataset({{"ds/sensor.yaml", bytesOf("model: vlp16\npose: {x: abc}\n")}}), convertDs, 1, "sensor.yaml"},
      {"sensor YAML", "misspelt key", dataset({{"ds/sensor.yaml", bytesOf("mdoel: vlp16\n")}}), convertDs, 1,
       "sensor.yaml"},
      {"preset YAML",
       "unknown parameter",
       {{"in.pcd", pcd},
        {"p.yaml", bytesOf("plugin: ground.z_threshold\n"
                           "parameters: {nope: 1}\n")}},
       {"run", "ground.z_threshold", "@T@/in.pcd", "--out", "@T@/out", "--preset", "@T@/p.yaml"},
       1,
       "p.yaml"},
      {"preset YAML",
       "preset of another plugin",
       {{"in.pcd", pcd}, {"p.yaml", bytesOf("plugin: idler.density\nparameters: {b_i: 6}\n")}},
       {"run", "ground.z_threshold", "@T@/in.pcd", "--out", "@T@/out", "--preset", "@T@/p.yaml"},
       1,
       "p.yaml"},
      {"preset YAML",
       "not YAML",
       {{"in.pcd", pcd}, {"p.yaml", bytesOf("plugin: [\n")}},
       {"run", "ground.z_threshold", "@T@/in.pcd", "--out", "@T@/out", "--preset", "@T@/p.yaml"},
       1,
       "p.yaml"},
      {"scene YAML",
       "invalid YAML",
       {{"s.yaml", bytesOf("name: x\nprimitives: [ {type: box,\n")}},
       {"simulate", "--scene", "@T@/s.yaml", "--frames", "1", "--out", "@T@/out"},
       1,
       "s.yaml"},
      {"scene YAML",
       "unknown primitive",
       {{"s.yaml",
         bytesOf("name: x\nsensor: {model: vlp16}\nprimitives:\n  - {type: dodecahedron, class: ground}\n")}},
       {"simulate", "--scene", "@T@/s.yaml", "--frames", "1", "--out", "@T@/out"},
       1,
       "s.yaml"},
      {"CLI arguments",
       "negative --frames",
       {{"in.pcd", pcd}},
       {"run", "ground.z_threshold", "@T@/in.pcd", "--out", "@T@/out", "--frames", "-3"},
       2,
       "--frames"},
      {"CLI arguments",
       "--set without =",
       {{"in.pcd", pcd}},
       {"run", "ground.z_threshold", "@T@/in.pcd", "--out", "@T@/out", "--set", "z_max"},
       2,
       "z_max"},
      {"CLI arguments",
       "--set value not a number",
       {{"in.pcd", pcd}},
       {"run", "ground.z_threshold", "@T@/in.pcd", "--out", "@T@/out", "--set", "z_max=abc"},
       2,
       "z_max"},
      {"CLI arguments",
       "unknown --set key",
       {{"in.pcd", pcd}},
       {"run", "ground.z_threshold", "@T@/in.pcd", "--out", "@T@/out", "--set", "zz=1"},
       2,
       "zz"},
      {"CLI arguments",
       "bad --roi",
       {{"in.pcd", pcd}},
       {"eval", "ground.z_threshold", "@T@/in.pcd", "--roi", "circle:3"},
       2,
       "circle:3"},
      {"CLI arguments",
       "bad udp:// spec",
       {},
       {"convert", "udp://1.2.3:99", "@T@/out", "--seconds", "1"},
       2,
       "udp://1.2.3:99"},
      {"CLI arguments",
       "bad --sensor-address",
       {},
       {"convert", "udp://127.0.0.1:0", "@T@/out", "--seconds", "1", "--sensor-address", "999.1.1.1"},
       2,
       "999.1.1.1"},
      {"CLI arguments",
       "unknown source scheme",
       {},
       {"convert", "tcp://1.2.3.4:5", "@T@/out"},
       1,
       "tcp://1.2.3.4:5"},
  };
  return c;
}

std::vector<Case> allCases() {
  std::vector<Case> c = cases();
  for (Case& b : bagCases()) c.push_back(std::move(b));
  return c;
}

QString describe(int code, const QString& out, const QString& err) {
  return QStringLiteral("exit %1\nstdout: %2\nstderr: %3").arg(code).arg(out, err);
}

// Every file and directory below `dir`, relative to it (hidden ones included).
QStringList tree(const QString& dir) {
  QStringList all;
  QDirIterator it(dir, QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot, QDirIterator::Subdirectories);
  while (it.hasNext()) all << QDir(dir).relativeFilePath(it.next());
  all.sort();
  return all;
}

struct Run {
  int code = -1;
  QString out, err;
};

Run runLimited(const QStringList& args, int timeoutMs = 120000) {
  QProcess p;
#if defined(__SANITIZE_ADDRESS__)
  // ASan reserves terabytes of shadow address space, so RLIMIT_AS cannot apply: its allocator limit does.
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("ASAN_OPTIONS",
             env.value("ASAN_OPTIONS") + ":max_allocation_size_mb=6144:allocator_may_return_null=1");
  p.setProcessEnvironment(env);
#else
  p.setChildProcessModifier([] {
    rlimit r{kAddressSpaceLimit, kAddressSpaceLimit};
    ::setrlimit(RLIMIT_AS, &r);
  });
#endif
  p.start(QString::fromStdString(test::cliPath()), args);
  Run r;
  if (!p.waitForStarted(20000) || !p.waitForFinished(timeoutMs)) {
    p.kill();
    p.waitForFinished();
    r.err = QStringLiteral("did not finish");
    return r;
  }
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1000 - p.exitCode();
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

}  // namespace

class TestBadInput : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY2(QFileInfo::exists(QString::fromStdString(test::cliPath())), "lidarbench-cli is not built");
  }

  // The limit leaves room for real work: a valid file converts under it.
  void validInputPassesUnderTheLimit() {
    QTemporaryDir dir;
    const std::string in = dir.filePath("in.pcd").toStdString();
    writeFrameFile(in, smallFrame(), FileFormat::Pcd);
    const Run r = runLimited({"convert", dir.filePath("in.pcd"), dir.filePath("out.las")});
    QVERIFY2(r.code == 0, qPrintable(describe(r.code, r.out, r.err)));
    const Run s =
        runLimited({"run", "ground.z_threshold", dir.filePath("in.pcd"), "--out", dir.filePath("o")});
    QVERIFY2(s.code == 0, qPrintable(describe(s.code, s.out, s.err)));
  }

  void matrix_data() {
    QTest::addColumn<int>("index");
    const auto all = allCases();
    for (size_t i = 0; i < all.size(); ++i)
      QTest::newRow(qPrintable(QStringLiteral("%1: %2").arg(all[i].kind, all[i].name))) << int(i);
  }
  void matrix() {
    QFETCH(int, index);
    const Case c = allCases()[static_cast<size_t>(index)];
    QTemporaryDir dir;
    for (const auto& [rel, bytes] : c.files) {
      const QString path = dir.filePath(QString::fromStdString(rel));
      QVERIFY(QDir().mkpath(QFileInfo(path).path()));
      writeFileAtomic(path.toStdString(), bytes);
    }
    QStringList args = c.args;
    for (QString& a : args) a.replace("@T@", dir.path());
    const QStringList before = tree(dir.path());
    const Run r = runLimited(args);
    const QString why = describe(r.code, r.out, r.err);
    QVERIFY2(r.code == c.exitCode, qPrintable(why));
    const QString err = r.err.trimmed();
    QVERIFY2(!err.isEmpty() && !err.contains('\n'), qPrintable(why));  // one line
    QVERIFY2(err.contains(c.names), qPrintable(why));                  // names the file / option
    QCOMPARE(tree(dir.path()), before);                                // nothing written or left behind
    qInfo("%s | %s | %d | %s", c.kind, c.name, r.code, qPrintable(QString(err).replace(dir.path(), "…")));
  }

  // UDP from an unexpected address: with --sensor-address the CLI ignores our packets (from 127.0.0.1),
  // counts them as rejected_sender and, having received nothing, writes nothing.
  void udpFromUnexpectedSender() {
    QTemporaryDir dir;
    QUdpSocket probe;  // a free port
    QVERIFY(probe.bind(QHostAddress::LocalHost, 0));
    const quint16 port = probe.localPort();
    probe.close();
    QProcess cli;
    cli.start(QString::fromStdString(test::cliPath()),
              {"convert", QStringLiteral("udp://127.0.0.1:%1").arg(port), dir.filePath("out"), "--seconds",
               "3", "--sensor-address", "192.0.2.201"});
    QVERIFY(cli.waitForStarted(10000));
    velodyne::DataPacketWriter writer(velodyne::Model::Vlp16, velodyne::ReturnMode::Strongest);
    QUdpSocket out;
    int sent = 0;
    for (int k = 0; k < 24000 && cli.state() == QProcess::Running; ++k) {
      velodyne::Firing f;
      f.azimuthDeg = std::fmod(k * 0.2, 360.0);
      f.timeUs = k * 55.296;
      for (auto& r : f.strongest) r = {5.0, 100};
      if (auto p = writer.add(f)) {
        out.writeDatagram(reinterpret_cast<const char*>(p->bytes.data()), 1206, QHostAddress::LocalHost,
                          port);
        if (++sent % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(30));
      }
    }
    QVERIFY(cli.waitForFinished(30000));
    const QString err = QString::fromUtf8(cli.readAllStandardError()).trimmed();
    const QString stdOut = QString::fromUtf8(cli.readAllStandardOutput());
    const QString why = describe(cli.exitCode(), stdOut, err);
    QVERIFY2(cli.exitCode() == 1, qPrintable(why));
    QVERIFY2(err.contains(QStringLiteral("udp://127.0.0.1:%1").arg(port)), qPrintable(why));
    QVERIFY2(err.contains(QStringLiteral("rejected")), qPrintable(why));
    QVERIFY(tree(dir.path()).isEmpty());
  }
};

QTEST_GUILESS_MAIN(TestBadInput)
#include "test_bad_input.moc"
