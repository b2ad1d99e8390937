// Security rules of the README ("Security notes"): the UDP listener binds only to the configured address;
// the sensor-address filter rejects other senders; plugins load only from the built-in, install and
// user-configured (absolute) directories, never the current directory; preset and scene files are data.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>

#include "../velodyne/synthetic_scan.h"
#include "lidarbench/atomic_file.h"
#include "lidarbench/io/formats.h"
#include "lidarbench/plugin/plugin_registry.h"
#include "lidarbench/velodyne/live.h"
#include "test_support.h"

using namespace lb;
using namespace lb::velodyne;

namespace {

std::vector<uint8_t> validPacket() {
  test::SyntheticScan scan;
  DataPacketWriter writer(Model::Vlp16, ReturnMode::Strongest);
  for (int k = 0;; ++k)
    if (auto p = writer.add(scan.firing(k))) return std::vector<uint8_t>(p->bytes.begin(), p->bytes.end());
}

// Sends `packet` from (fromAddress, any port) to (toAddress, port).
bool sendFrom(uint32_t fromAddress, uint32_t toAddress, uint16_t port, const std::vector<uint8_t>& packet) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in from{};
  from.sin_family = AF_INET;
  from.sin_addr.s_addr = htonl(fromAddress);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&from), sizeof from) != 0) {
    ::close(fd);
    return false;
  }
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  to.sin_addr.s_addr = htonl(toAddress);
  const bool ok = ::sendto(fd, packet.data(), packet.size(), 0, reinterpret_cast<const sockaddr*>(&to),
                           sizeof to) == static_cast<ssize_t>(packet.size());
  ::close(fd);
  return ok;
}

// The local address of the UDP socket on `port` in /proc/net/udp ("" when none).
QString boundAddressOf(uint16_t port) {
  QFile f("/proc/net/udp");
  if (!f.open(QIODevice::ReadOnly)) return {};
  const QString hexPort = QStringLiteral("%1").arg(port, 4, 16, QLatin1Char('0')).toUpper();
  for (const QByteArray& line : f.readAll().split('\n')) {
    const QList<QByteArray> cols = line.simplified().split(' ');
    if (cols.size() < 2 || !cols[1].endsWith(":" + hexPort.toLatin1())) continue;
    const uint32_t raw = cols[1].left(8).toUInt(nullptr, 16);  // network order, printed as host integer
    in_addr a{};
    a.s_addr = raw;
    return QString::fromLatin1(inet_ntoa(a));
  }
  return {};
}

constexpr uint32_t kLoopback1 = 0x7F000001, kLoopback2 = 0x7F000002;

LiveOptions endpoint(const char* spec) {
  LiveOptions o;
  o.endpoint = parseUdpSpec(spec);
  o.queueFrames = 100;
  return o;
}

}  // namespace

class TestSecurity : public QObject {
  Q_OBJECT

 private slots:
  // Bound to 127.0.0.1, the socket is not reachable through another local address (127.0.0.2).
  void listenerBindsOnlyTheConfiguredAddress() {
    LiveSource live(endpoint("udp://127.0.0.1:0"));
    const uint16_t port = live.boundPort();
    QCOMPARE(boundAddressOf(port), QStringLiteral("127.0.0.1"));
    const auto packet = validPacket();
    QVERIFY(sendFrom(kLoopback1, kLoopback2, port, packet));  // to the other address: not for us
    QVERIFY(sendFrom(kLoopback1, kLoopback1, port, packet));
    QTRY_COMPARE_WITH_TIMEOUT(counterValue(live.counters(), "received"), int64_t(1), 10000);
    QTest::qWait(300);
    QCOMPARE(counterValue(live.counters(), "received"), int64_t(1));
  }

  // --sensor-address: datagrams from any other source address are counted as rejected and never decoded.
  void sensorAddressFilterRejectsOtherSenders() {
    LiveOptions o = endpoint("udp://0.0.0.0:0");
    o.sensorAddress = kLoopback2;
    LiveSource live(o);
    const uint16_t port = live.boundPort();
    QCOMPARE(boundAddressOf(port), QStringLiteral("0.0.0.0"));
    const auto packet = validPacket();
    for (int i = 0; i < 5; ++i) QVERIFY(sendFrom(kLoopback1, kLoopback1, port, packet));
    for (int i = 0; i < 3; ++i) QVERIFY(sendFrom(kLoopback2, kLoopback1, port, packet));
    QTRY_COMPARE_WITH_TIMEOUT(counterValue(live.counters(), "rejected_sender"), int64_t(5), 10000);
    QTRY_COMPARE_WITH_TIMEOUT(counterValue(live.counters(), "received"), int64_t(3), 10000);
    live.finishStream();
    QCOMPARE(counterValue(live.counters(), "data_packets"), int64_t(3));
  }

  // LB_PLUGIN_PATH entries that are empty or relative (which would mean the current directory) are ignored.
  void pluginSearchPathHasNoRelativeEntries() {
    qputenv("LB_PLUGIN_PATH", ":.:plugins:./x:/opt/lb-plugins");
    const auto dirs = PluginRegistry::defaultDirectories();
    qunsetenv("LB_PLUGIN_PATH");
    QVERIFY(!dirs.empty());
    for (const std::string& d : dirs) QVERIFY2(!d.empty() && d.front() == '/', d.c_str());
    QCOMPARE(dirs.back(), std::string("/opt/lb-plugins"));
    QCOMPARE(std::count(dirs.begin(), dirs.end(), std::string("/opt/lb-plugins")), 1L);
  }

  // A plugin lying in the current directory is not loaded, even with "." in LB_PLUGIN_PATH; the same file
  // in a configured absolute directory is.
  void pluginInTheCurrentDirectoryIsNotLoaded() {
    const QString plugin =
        QString::fromStdString(test::binaryDir()) + "/tests/plugins/liblb_test_plugin_objects.so";
    QVERIFY2(QFileInfo::exists(plugin), "the test plugin (tests/cli) is not built");
    QTemporaryDir cwd;
    QVERIFY(QFile::copy(plugin, cwd.filePath("liblb_test_plugin_objects.so")));
    auto listed = [&](const QString& pluginPath) {
      QProcess p;
      p.setWorkingDirectory(cwd.path());
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      env.insert("LB_PLUGIN_PATH", pluginPath);
      p.setProcessEnvironment(env);
      p.start(QString::fromStdString(test::cliPath()), {"plugins"});
      p.waitForFinished(60000);
      return QString::fromUtf8(p.readAllStandardOutput()).contains("test.intensity_objects");
    };
    QVERIFY(!listed(QStringLiteral(".:plugins:")));
    QVERIFY(listed(cwd.path()));
  }

  // Preset and scene files are data: a value that looks like a shell command is refused as a value, and
  // nothing runs.
  void presetAndSceneFilesAreData() {
    QTemporaryDir dir;
    const QString marker = dir.filePath("pwned");
    const std::string frame = dir.filePath("in.pcd").toStdString();
    Frame f;
    for (int i = 0; i < 20; ++i) f.push(float(i), 0, 0);
    writeFrameFile(frame, f, FileFormat::Pcd);
    writeFileAtomic(dir.filePath("p.yaml").toStdString(),
                    QStringLiteral("plugin: ground.z_threshold\nparameters: {z_max: \"$(touch %1)\"}\n")
                        .arg(marker)
                        .toStdString());
    const auto r = test::runCli({"run", "ground.z_threshold", QString::fromStdString(frame), "--out",
                                 dir.filePath("out"), "--preset", dir.filePath("p.yaml")});
    QVERIFY2(r.exitCode != 0 && r.err.contains("p.yaml"), qPrintable(r.err));
    writeFileAtomic(dir.filePath("s.yaml").toStdString(),
                    QStringLiteral("name: x\nsensor: {model: vlp16, pose: {x: 0, y: 0, z: \"`touch %1`\"}}\n"
                                   "primitives: []\n")
                        .arg(marker)
                        .toStdString());
    const auto s = test::runCli(
        {"simulate", "--scene", dir.filePath("s.yaml"), "--frames", "1", "--out", dir.filePath("sim")});
    QVERIFY2(s.exitCode != 0 && s.err.contains("s.yaml"), qPrintable(s.err));
    QVERIFY(!QFileInfo::exists(marker));
  }
};

QTEST_GUILESS_MAIN(TestSecurity)
#include "test_security.moc"
