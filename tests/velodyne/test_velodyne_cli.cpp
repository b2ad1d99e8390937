// lidarbench-cli convert / record / replay on captures (label cli).
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QUdpSocket>
#include <QtTest>

#include "lidarbench/atomic_file.h"
#include "lidarbench/dataset.h"
#include "lidarbench/velodyne/capture.h"
#include "synthetic_scan.h"
#include "test_support.h"

using namespace lb;
using namespace lb::velodyne;

namespace {

uint16_t freePort() {
  QUdpSocket s;
  s.bind(QHostAddress::LocalHost, 0);
  return s.localPort();
}

}  // namespace

class TestVelodyneCli : public QObject {
  Q_OBJECT

 private slots:
  void convertCaptureWritesDatasetRoot() {
    const std::string path = test::testData("velodyne/vlp16_scanparser.pcap");
    if (path.empty()) QFAIL("test data missing (tests/data)");
    QTemporaryDir dir;
    const QString out = dir.path() + "/ds";
    const auto r = test::runCli({"convert", QString::fromStdString(path), out, "--format", "bin"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("2 frames, 15744 points"), qPrintable(r.out));
    QVERIFY(r.out.contains("skipped_not_ipv4: 1"));   // the ARP frame
    QVERIFY(r.out.contains("skipped_truncated: 1"));  // the cut-off last record
    QVERIFY(r.out.contains("position_packets: 36"));
    const auto rows = parseIndexCsv(readFileText((out + "/frames/index.csv").toStdString()), "index.csv");
    QCOMPARE(rows.size(), size_t(2));
    QVERIFY(rows[0].partial && rows[1].partial);
    QCOMPARE(rows[0].points + rows[1].points, int64_t(15744));
    const QString index = QString::fromStdString(readFileText((out + "/frames/index.csv").toStdString()));
    QVERIFY2(
        index.contains("# velodyne: model=vlp16 return=strongest cut_angle=0 min_range=0.3 max_range=200"),
        qPrintable(index));
    QVERIFY(QFile::exists(out + "/frames/frame_000001.bin"));
    QVERIFY(QFile::exists(out + "/sensor.yaml"));
    // A second convert into the same root is refused, nothing overwritten.
    const auto again = test::runCli({"convert", QString::fromStdString(path), out, "--format", "bin"});
    QCOMPARE(again.exitCode, 1);
  }

  void convertOptionsAndErrors() {
    const std::string path = test::testData("velodyne/hdl32e_example.pcap");
    if (path.empty()) QFAIL("test data missing (tests/data)");
    QTemporaryDir dir;
    auto r = test::runCli(
        {"convert", QString::fromStdString(path), dir.path() + "/a", "--format", "bin", "--model", "vlp64"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("--model"));
    r = test::runCli({"convert", QString::fromStdString(path), dir.path() + "/b", "--format", "bin",
                      "--cut-angle", "400"});
    QCOMPARE(r.exitCode, 2);
    r = test::runCli({"convert", QString::fromStdString(path), dir.path() + "/c", "--format", "bin",
                      "--max-range", "10", "--cut-angle", "90"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("dropped_above_max_range: "));
    QVERIFY(!r.out.contains("dropped_above_max_range: 0\n"));
    QVERIFY(!QDir(dir.path() + "/a").exists());
    // A file that is not a capture: one clear line, exit 1.
    const QString junk = dir.path() + "/junk.pcap";
    QFile f(junk);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray("\xd4\xc3\xb2\xa1 this is not a capture", 27));
    f.close();
    r = test::runCli({"convert", junk, dir.path() + "/d", "--format", "bin"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(junk), qPrintable(r.err));
  }

  // A capture at ROOT/frames/recording.pcap is a dataset whose frames are the decoder's rotations.
  void captureDatasetRoot() {
    test::SyntheticScan scan;
    scan.firings = test::SyntheticScan::firingsFor(Model::Vlp16, 10.0, 2.0);
    QTemporaryDir dir;
    QDir().mkpath(dir.path() + "/root/frames");
    writeFileAtomic((dir.path() + "/root/frames/recording.pcap").toStdString(),
                    scan.capture(ReturnMode::Strongest, 5000.0));
    const auto r = test::runCli({"convert", dir.path() + "/root", dir.path() + "/out", "--format", "bin"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("3 frames"), qPrintable(r.out));
  }

  void recordReplayRoundTrip() {
    const std::string path = test::testData("velodyne/vlp16_rust_lidar_utils.pcap");
    if (path.empty()) QFAIL("test data missing (tests/data)");
    QTemporaryDir dir;
    const QString recorded = dir.path() + "/rec.pcap";
    const uint16_t dataPort = freePort(), positionPort = freePort();
    QProcess record;
    record.start(QString::fromStdString(test::cliPath()),
                 {"record", QString("udp://127.0.0.1:%1").arg(dataPort), "--out", recorded, "--seconds", "4",
                  "--position-port", QString::number(positionPort)});
    QVERIFY(record.waitForStarted(10000));
    QString started;
    QTRY_VERIFY_WITH_TIMEOUT((started += record.readAllStandardOutput()).contains("recording"), 20000);
    const auto replay = test::runCli({"replay", QString::fromStdString(path), "--to",
                                      QString("udp://127.0.0.1:%1").arg(dataPort), "--position-port",
                                      QString::number(positionPort), "--rate", "2"});
    QCOMPARE(replay.exitCode, 0);
    QVERIFY2(replay.out.contains("84 data packets, 16 position packets"), qPrintable(replay.out));
    QVERIFY(record.waitForFinished(30000));
    QCOMPARE(record.exitCode(), 0);
    const QString summary = started + record.readAllStandardOutput();
    if (summary.contains("dropped_by_kernel: ") && !summary.contains("dropped_by_kernel: 0"))
      QSKIP("the kernel dropped datagrams (overloaded machine)");
    QVERIFY2(summary.contains("84 data packets, 16 position packets"), qPrintable(summary));
    // The recorded pcap reads back as the original: same frames, same points.
    VelodyneCapture original(path, DecoderOptions{}), copy(recorded.toStdString(), DecoderOptions{});
    QCOMPARE(counterValue(copy.counters(), "data_packets"), int64_t(84));
    QCOMPARE(counterValue(copy.counters(), "position_packets"), int64_t(16));
    QCOMPARE(*copy.frameCount(), *original.frameCount());
    for (int64_t i = 0; i < *copy.frameCount(); ++i) QCOMPARE(copy.readFrame(i).x, original.readFrame(i).x);
    QCOMPARE(copy.dataPort(), dataPort);  // not 2368: found by the payload size
  }

  void replayAndRecordUsage() {
    auto r = test::runCli({"replay", "x.pcap"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("--to"));
    r = test::runCli({"replay", "/nonexistent.pcap", "--to", "udp://127.0.0.1:9"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY(r.err.contains("/nonexistent.pcap"));
    r = test::runCli({"replay", "/nonexistent.pcap", "--to", "udp://127.0.0.1:9", "--rate", "0"});
    QCOMPARE(r.exitCode, 2);
    r = test::runCli({"record", "udp://127.0.0.1:9", "--out", "/tmp/x.pcap"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("--seconds"));
    r = test::runCli({"record", "udp://1.2.3:9", "--out", "/tmp/x.pcap", "--seconds", "1"});
    QCOMPARE(r.exitCode, 2);
    QTemporaryDir dir;
    r = test::runCli({"record", "udp://127.0.0.1:0", "--out", dir.path() + "/x.pcap", "--seconds", "1"});
    QCOMPARE(r.exitCode, 2);
    r = test::runCli({"record", "udp://203.0.113.7:2368", "--out", dir.path() + "/y.pcap", "--seconds", "1"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY(!QFile::exists(dir.path() + "/y.pcap"));
  }

  void liveSourceInRun() {
    // udp:// is a SOURCE wherever one is accepted: with nothing sent, convert ends after --seconds.
    QTemporaryDir dir;
    const auto r = test::runCli({"convert", QString("udp://127.0.0.1:%1").arg(freePort()),
                                 dir.path() + "/live", "--format", "bin", "--seconds", "0.5"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("0 frames"), qPrintable(r.out));
    QVERIFY(r.out.contains("received: 0"));
  }
};

QTEST_GUILESS_MAIN(TestVelodyneCli)
#include "test_velodyne_cli.moc"
