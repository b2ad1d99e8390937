// HDF5 recordings: a bit-identical round trip of every point field, labels, objects and poses; the
// structure h5dump (hdf5-tools) sees; simulate/convert --format hdf5 and the file as a SOURCE; and one
// clear error naming the file and the group for each kind of bad input.
#include <hdf5.h>

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cstring>
#include <fstream>

#include "lidarbench/atomic_file.h"
#include "lidarbench/dataset.h"
#include "lidarbench/io/formats.h"
#include "lidarbench/io/hdf5.h"
#include "lidarbench/sim/sim_source.h"
#include "test_support.h"

using namespace lb;
using lb::test::errorOf;

namespace {

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

QString frameDifference(const Frame& a, const Frame& b) {
  if (!sameBits(a.x, b.x) || !sameBits(a.y, b.y) || !sameBits(a.z, b.z)) return "x/y/z";
  if (!sameBits(a.intensity, b.intensity)) return "intensity";
  if (!sameBits(a.ring, b.ring)) return "ring";
  if (!sameBits(a.azimuth, b.azimuth)) return "azimuth";
  if (!sameBits(a.timeOffset, b.timeOffset)) return "time_offset";
  if (!sameBits(a.returnIndex, b.returnIndex)) return "return_index";
  if (!sameBits(a.gpsTime, b.gpsTime)) return "gps_time";
  if (a.attributes != b.attributes) return QString("attributes %1 vs %2").arg(a.attributes).arg(b.attributes);
  if (a.origin != b.origin || a.timestamp != b.timestamp || a.partial != b.partial)
    return "origin/timestamp/partial";
  return {};
}

// A frame with every field set to awkward values: a UTM-sized origin, negative zeros, GPS times.
Frame richFrame(size_t n) {
  Frame f;
  f.attributes =
      Frame::kIntensity | Frame::kRing | Frame::kAzimuth | Frame::kTime | Frame::kReturn | Frame::kGpsTime;
  f.origin = {570123.25, 5712345.5, 12.125};
  f.timestamp = 1234.5678901234;
  f.partial = true;
  f.resize(n);
  for (size_t i = 0; i < n; ++i) {
    f.x[i] = std::sin(float(i)) * 40.0f;
    f.y[i] = i == 3 ? -0.0f : std::cos(float(i) * 0.7f) * 40.0f;
    f.z[i] = float(i % 17) * 0.1f - 1.0f;
    f.intensity[i] = float(i % 256);
    f.ring[i] = i % 5 == 0 ? kNoRing : uint16_t(i % 16);
    f.azimuth[i] = float(i) * 0.19921875f;
    f.timeOffset[i] = float(i) * 5.5296e-5f;
    f.returnIndex[i] = uint8_t(i % 2);
    f.gpsTime[i] = 3.0e8 + double(i) * 1e-6;
  }
  return f;
}

FrameLabels richTruth(const Frame& f) {
  FrameLabels t;
  for (size_t i = 0; i < f.size(); ++i) t.points.push_back(packLabel(uint16_t(i % 14), uint16_t(i % 3)));
  t.objects.push_back({1, kObstacle, {1.5, -2.25, 0.125}, {1, -3, 0}, {2, -1.5, 0.25}, 12.5, 1.0});
  t.objects.push_back({2, kPerson, {10, 20, 1}, {9.75, 19.5, 0}, {10.25, 20.5, 1.8}, 0, 0.75});
  return t;
}

Hdf5Metadata richMetadata() {
  Hdf5Metadata m;
  m.source = "unit test";
  m.scene = "synthetic";
  m.seed = 42;
  m.sensor = SensorSetup{
      "vlp16", {0, 0, 1.45, 0, 26, 0}, {-15, -13, -11, -9, -7, -5, -3, -1, 1, 3, 5, 7, 9, 11, 13, 15}};
  m.classes.addClass("conveyor_frame", "#123456", 100);
  return m;
}

std::string writeRich(const std::string& path) {
  Hdf5Writer w(path, richMetadata());
  const Frame a = richFrame(70000);  // more than one chunk of 65,536 points
  const FrameLabels ta = richTruth(a);
  w.writeFrame(a, &ta, Pose{1, 2, 3, 4, 5, 6});
  Frame empty;
  empty.index = 1;
  w.writeFrame(empty);
  const Frame c = richFrame(10);
  w.writeFrame(c, nullptr, std::nullopt);
  w.commit();
  return path;
}

QString h5dump(const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(LB_H5DUMP), args);
  if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit) return "h5dump did not run";
  return QString::fromUtf8(p.readAllStandardOutput()) + QString::fromUtf8(p.readAllStandardError());
}

// Opens our file for writing to damage one dataset of frame 0.
void replaceDataset(const std::string& path, const char* name, hid_t type, int rank, const hsize_t* dims,
                    const void* data) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t group = H5Gopen2(file, "/frames/frame_000000", H5P_DEFAULT);
  if (H5Lexists(group, name, H5P_DEFAULT) > 0) H5Ldelete(group, name, H5P_DEFAULT);
  if (type >= 0) {
    const hid_t space = H5Screate_simple(rank, dims, nullptr);
    const hid_t set = H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Dclose(set);
    H5Sclose(space);
  }
  H5Gclose(group);
  H5Fclose(file);
}

}  // namespace

class TestHdf5 : public QObject {
  Q_OBJECT

 private slots:
  void roundTripIsBitIdentical() {
    QTemporaryDir dir;
    const std::string path = writeRich(dir.path().toStdString() + "/rich.h5");
    QCOMPARE(detectFormat(path), FileFormat::Hdf5);
    auto source = openSource(path);
    auto* h5 = dynamic_cast<Hdf5Source*>(source.get());
    QVERIFY(h5);
    QCOMPARE(*source->frameCount(), int64_t(3));
    const Frame a = source->readFrame(0);
    QCOMPARE(frameDifference(a, richFrame(70000)), QString());
    QCOMPARE(a.index, int64_t(0));
    QCOMPARE(*source->truth(a), richTruth(richFrame(70000)));
    QCOMPARE(*h5->pose(0), (Pose{1, 2, 3, 4, 5, 6}));
    const Frame empty = source->readFrame(1);
    QVERIFY(empty.empty());
    QVERIFY(!source->truth(empty));
    QVERIFY(!h5->pose(1));
    QCOMPARE(frameDifference(source->readFrame(2), richFrame(10)), QString());
    // File attributes.
    const Hdf5Metadata& m = h5->metadata();
    QCOMPARE(m.source, std::string("unit test"));
    QCOMPARE(m.scene, std::string("synthetic"));
    QCOMPARE(*m.seed, uint64_t(42));
    QCOMPARE(source->sensor()->model, std::string("vlp16"));
    QCOMPARE(source->sensor()->pose, (Pose{0, 0, 1.45, 0, 26, 0}));
    QCOMPARE(source->sensor()->elevationsDeg.size(), size_t(16));
    QVERIFY(m.classes.findByName("conveyor_frame"));
    QCOMPARE(m.classes.classes().size(), ClassTable::builtin().classes().size() + 1);
    QVERIFY(errorOf([&] { source->readFrame(3); }).contains("frame 3 does not exist"));
    // Nothing but the file itself is left in the directory (the writer stages and renames).
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
  }

  void uncommittedWriterLeavesNothing() {
    QTemporaryDir dir;
    {
      Hdf5Writer w(dir.path().toStdString() + "/never.h5", {});
      w.writeFrame(richFrame(5));
    }
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 0);
    Hdf5Writer w(dir.path().toStdString() + "/x.h5", {});
    Frame f = richFrame(5);
    FrameLabels wrong;
    wrong.points = {1, 2};
    QVERIFY(errorOf([&] {
              w.writeFrame(f, &wrong);
            }).contains("group /frames/frame_000000: 2 labels for 5 points"));
  }

  void h5dumpSeesTheStructure() {
    QTemporaryDir dir;
    const std::string path = writeRich(dir.path().toStdString() + "/rich.h5");
    const QString header = h5dump({"-p", "-H", QString::fromStdString(path)});
    for (const char* expected :
         {"GROUP \"frames\"",      "GROUP \"frame_000000\"", "GROUP \"frame_000002\"",
          "DATASET \"x\"",         "DATASET \"labels\"",     "DATASET \"objects\"",
          "DATASET \"gps_time\"",  "H5T_IEEE_F32LE",         "H5T_STD_U16LE",
          "H5T_STD_U32LE",         "H5T_COMPOUND",           "\"centroid\"",
          "CHUNKED ( 65536 )",     "PREPROCESSING SHUFFLE",  "COMPRESSION DEFLATE",
          "ATTRIBUTE \"classes\"", "ATTRIBUTE \"sensor\"",   "ATTRIBUTE \"seed\"",
          "ATTRIBUTE \"pose\"",    "ATTRIBUTE \"origin\"",   "SIMPLE { ( 70000 ) / ( 70000 ) }"})
      QVERIFY2(header.contains(expected), expected);
    QVERIFY(h5dump({"-a", "/seed", QString::fromStdString(path)}).contains("(0): 42"));
    QVERIFY(h5dump({"-a", "/format", QString::fromStdString(path)}).contains("\"lidarbench-hdf5\""));
    const QString ring = h5dump({"-d", "/frames/frame_000002/ring", QString::fromStdString(path)});
    QVERIFY2(ring.contains("65535, 1, 2, 3, 4, 65535, 6, 7, 8, 9"), qPrintable(ring));
  }

  void simulateAndConvertThroughTheCli() {
    QTemporaryDir dir;
    const QString file = dir.path() + "/yard.h5";
    auto r = test::runCli({"simulate", "--scene", "crane_yard?tilt=10", "--frames", "3", "--out", file,
                           "--format", "hdf5", "--seed", "5"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    auto source = openSource(file.toStdString());
    auto sim = sim::makeSimulator(sim::parseSimSpec("sim:crane_yard?tilt=10&seed=5"));
    auto* h5 = dynamic_cast<Hdf5Source*>(source.get());
    QCOMPARE(h5->metadata().scene, std::string("crane_yard"));
    QCOMPARE(*h5->metadata().seed, uint64_t(5));
    QCOMPARE(h5->metadata().source, std::string("sim:crane_yard?tilt=10"));
    for (int64_t i = 0; i < 3; ++i) {
      FrameLabels truth;
      Frame expected = sim->frame(i, &truth);
      const Frame got = source->readFrame(i);
      QCOMPARE(frameDifference(got, expected), QString());
      QCOMPARE(*source->truth(got), truth);
      QCOMPARE(*h5->pose(i), sim->poseAt(expected.timestamp));
    }
    // HDF5 → dataset root (with poses.csv) → HDF5 again, and HDF5 → HDF5.
    const QString ds = dir.path() + "/ds", again = dir.path() + "/again.h5", copy = dir.path() + "/copy.h5";
    r = test::runCli({"convert", file, ds, "--format", "bin"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const auto poses = parsePosesCsv(readFileText(ds.toStdString() + "/poses.csv"), "poses.csv");
    QCOMPARE(poses.size(), size_t(3));
    QCOMPARE(poses[1].pose, *h5->pose(1));
    QVERIFY(std::filesystem::exists(ds.toStdString() + "/labels/frame_000002.label"));
    r = test::runCli({"convert", ds, again});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    auto back = openSource(again.toStdString());
    QCOMPARE(*dynamic_cast<Hdf5Source*>(back.get())->pose(2), *h5->pose(2));
    QCOMPARE(back->truth(back->readFrame(2))->points, source->truth(source->readFrame(2))->points);
    r = test::runCli({"convert", file, copy, "--format", "hdf5", "--frames", "2"});
    QVERIFY2(r.exitCode == 0 && r.out.contains("2 frames"), qPrintable(r.err + r.out));
    auto copied = openSource(copy.toStdString());
    QCOMPARE(*copied->frameCount(), int64_t(2));
    QCOMPARE(frameDifference(copied->readFrame(1), source->readFrame(1)), QString());
    QCOMPARE(dynamic_cast<Hdf5Source*>(copied.get())->metadata().scene, std::string("crane_yard"));
    // A directory is not an HDF5 output.
    r = test::runCli(
        {"simulate", "--scene", "room", "--frames", "1", "--out", dir.path(), "--format", "hdf5"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("is a directory"), qPrintable(r.err));
  }

  void badInputIsOneClearError() {
    QTemporaryDir dir;
    const std::string base = dir.path().toStdString();
    const std::string text = base + "/text.h5";
    std::ofstream(text) << "x,y,z\n1,2,3\n";
    QVERIFY(errorOf([&] { openSource(text); }).contains("text.h5: not an HDF5 file"));
    auto r = test::runCli({"convert", QString::fromStdString(text), QString::fromStdString(base + "/o.h5")});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("text.h5: not an HDF5 file") && r.err.count('\n') == 1, qPrintable(r.err));

    const std::string noFrames = base + "/noframes.h5";
    H5Fclose(H5Fcreate(noFrames.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    QVERIFY(errorOf([&] { openSource(noFrames); }).contains("noframes.h5: missing group /frames"));

    const std::string truncated = base + "/truncated.h5";
    writeRich(truncated);
    std::filesystem::resize_file(truncated, std::filesystem::file_size(truncated) / 2);
    QVERIFY(errorOf([&] { openSource(truncated); }).contains("truncated.h5: cannot open as HDF5"));

    const auto damaged = [&](const char* name, hid_t type, int rank, std::vector<hsize_t> dims) {
      const std::string path = base + "/damaged.h5";
      writeRich(path);
      std::vector<double> zeros(1 << 20, 0.0);
      replaceDataset(path, name, type, rank, dims.data(), zeros.data());
      auto source = openSource(path);
      return errorOf([&] { source->readFrame(0); });
    };
    const QString where = QString::fromStdString(base) + "/damaged.h5: group /frames/frame_000000: ";
    QCOMPARE(damaged("y", -1, 1, {1}), where + "missing dataset 'y'");
    QCOMPARE(damaged("ring", H5T_IEEE_F64LE, 1, {70000}),
             where + "dataset 'ring' must be uint16, not float64");
    QCOMPARE(damaged("x", H5T_IEEE_F32LE, 2, {35000, 2}), where + "dataset 'x' must be one-dimensional");
    QCOMPARE(damaged("intensity", H5T_IEEE_F32LE, 1, {69999}),
             where + "dataset 'intensity' has 69999 values for 70000 points");
    QCOMPARE(damaged("labels", H5T_STD_U32LE, 1, {7}),
             where + "dataset 'labels' has 7 values for 70000 points");
    QVERIFY(damaged("objects", H5T_IEEE_F64LE, 1, {2})
                .startsWith(where + "dataset 'objects' must be a compound"));
  }
};

QTEST_GUILESS_MAIN(TestHdf5)
#include "test_hdf5.moc"
