// Smoke test under Xvfb: `lidarbench` with no argument starts on its default (sim:conveyor), reaches a
// rendered frame and quits cleanly. The same with a file SOURCE, which every build can read.
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "widget_test_util.h"

using namespace lb;

namespace {
struct Run {
  int exitCode = -1;
  bool normalExit = false;
  QString err;
};

Run runGui(const QStringList& args) {
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  QTemporaryDir config;
  env.insert(QStringLiteral("XDG_CONFIG_HOME"), config.path());
  p.setProcessEnvironment(env);
  p.start(QString::fromStdString(test::binaryDir() + "/bin/lidarbench"),
          QStringList{"--exit-after-first-frame"} + args);
  Run r;
  if (!p.waitForStarted(10000)) return r;
  if (!p.waitForFinished(120000)) {
    p.kill();
    p.waitForFinished();
    r.err = QStringLiteral("timed out\n") + QString::fromUtf8(p.readAllStandardError());
    return r;
  }
  r.normalExit = p.exitStatus() == QProcess::NormalExit;
  r.exitCode = p.exitCode();
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}
}  // namespace

class TestWidgetsSmoke : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void fileSourceReachesAFrame() {
    QTemporaryDir dir;
    const std::string root = test::writeDataset(dir.filePath(QStringLiteral("ds")).toStdString(), 2);
    const Run r = runGui({QString::fromStdString(root)});
    QVERIFY2(r.normalExit && r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.err.contains(QLatin1String("first frame rendered")), qPrintable(r.err));
  }

  // A ROS 2 bag (the VLS-128 test bag folder) opens in the GUI and its first frame reaches the screen.
  void bagSourceReachesAFrame() {
    const std::string meta = test::testData("rosbag2/vls128/metadata.yaml");
    QVERIFY2(!meta.empty(), "tests/data/rosbag2/vls128 is missing");
    const Run r = runGui({QFileInfo(QString::fromStdString(meta)).absolutePath()});
    QVERIFY2(r.normalExit && r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.err.contains(QLatin1String("first frame rendered")) &&
                 r.err.contains(QLatin1String("135097 points")),
             qPrintable(r.err));
  }

  // The default start prints nothing but errors (no VTK warnings, no per-frame noise): watched for a few
  // seconds of streaming, then closed.
  void defaultStartIsQuiet() {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    QTemporaryDir config, runtime;  // a runtime directory, so Qt has nothing to say about it either
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), config.path());
    env.insert(QStringLiteral("XDG_RUNTIME_DIR"), runtime.path());
    p.setProcessEnvironment(env);
    p.start(QString::fromStdString(test::binaryDir() + "/bin/lidarbench"), QStringList{});
    QVERIFY(p.waitForStarted(10000));
    QTest::qWait(10000);
    QVERIFY2(p.state() == QProcess::Running, qPrintable(QString::fromUtf8(p.readAllStandardError())));
    p.terminate();
    if (!p.waitForFinished(20000)) {
      p.kill();
      p.waitForFinished();
    }
    const QString err =
        QString::fromUtf8(p.readAllStandardError()) + QString::fromUtf8(p.readAllStandardOutput());
    QVERIFY2(err.trimmed().isEmpty(), qPrintable(err.left(2000)));
  }

  void defaultStartReachesAFrame() {
    const Run r = runGui({});
    QVERIFY2(r.normalExit && r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.err.contains(QLatin1String("first frame rendered")), qPrintable(r.err));
  }
};

QTEST_GUILESS_MAIN(TestWidgetsSmoke)
#include "test_widgets_smoke.moc"
