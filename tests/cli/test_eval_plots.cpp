// lidarbench-cli eval: the plots as PNGs with DISPLAY unset (--plots DIR, the GUI's charts rendered
// offscreen), embedded by --markdown; scoring the classes the plugin predicts by default (--all-classes
// otherwise), with the choice in the JSON report.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <set>

#include "lidarbench/atomic_file.h"
#include "render/image.h"
#include "test_support.h"

using namespace lb;

namespace {
struct Run {
  int code = -1;
  QString err;
};
Run cli(const QStringList& args) {
  QProcess p;
  p.start(QString::fromStdString(test::binaryDir() + "/bin/lidarbench-cli"), args);
  Run r;
  if (!p.waitForFinished(600000)) {
    p.kill();
    p.waitForFinished();
    r.err = QStringLiteral("timed out");
    return r;
  }
  r.code = p.exitCode();
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}
QJsonObject readJson(const QString& path) {
  return QJsonDocument::fromJson(QByteArray::fromStdString(readFileText(path.toStdString()))).object();
}
const QString kSource = QStringLiteral("sim:conveyor?frames=2");
}  // namespace

class TestEvalPlots : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private Q_SLOTS:
  void initTestCase() { QVERIFY2(qEnvironmentVariableIsEmpty("DISPLAY"), "runs without a display"); }

  void plotsAndMarkdown() {
    const QString plots = dir_.filePath(QStringLiteral("report/plots"));
    const QString md = dir_.filePath(QStringLiteral("report/report.md"));
    std::filesystem::create_directories(dir_.filePath(QStringLiteral("report")).toStdString());
    const Run r = cli({"eval", "idler.density", kSource, "--plots", plots, "--markdown", md, "--json",
                       dir_.filePath(QStringLiteral("predicted.json"))});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));  // no VTK warnings either
    const std::string text = readFileText(md.toStdString());
    for (const char* name : {"plot_stage_times.png", "plot_frame_counts.png", "plot_object_map.png"}) {
      const QString png = plots + QLatin1Char('/') + QLatin1String(name);
      QVERIFY2(QFileInfo::exists(png), qPrintable(png));
      const render::Image img = render::readPng(png.toStdString());
      QCOMPARE(img.width, 960);
      std::set<uint32_t> colours;
      for (size_t i = 0; i + 2 < img.rgb.size(); i += 3 * 97)
        colours.insert(uint32_t(img.rgb[i]) << 16 | uint32_t(img.rgb[i + 1]) << 8 | img.rgb[i + 2]);
      QVERIFY2(colours.size() > 3, name);  // drawn, not blank
      const std::string link = std::string("(plots/") + name + ")";
      QVERIFY2(text.find(link) != std::string::npos, qPrintable(QString::fromStdString(text)));
    }
  }

  void scoresThePredictedClassesByDefault() {
    const QJsonObject predicted = readJson(dir_.filePath(QStringLiteral("predicted.json")));
    QCOMPARE(predicted.value(QStringLiteral("classes")).toString(), QStringLiteral("predicted"));
    QCOMPARE(predicted.value(QStringLiteral("scored_classes")).toArray(),
             (QJsonArray{QStringLiteral("ground"), QStringLiteral("idler_support")}));
    const QJsonObject objects =
        predicted.value(QStringLiteral("objects")).toObject().value(QStringLiteral("per_class")).toObject();
    QVERIFY(objects.contains(QStringLiteral("idler_support")));
    QVERIFY2(!objects.contains(QStringLiteral("belt")), "belt objects scored though never predicted");

    const QString all = dir_.filePath(QStringLiteral("all.json"));
    const Run r = cli({"eval", "idler.density", kSource, "--all-classes", "--json", all});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonObject every = readJson(all);
    QCOMPARE(every.value(QStringLiteral("classes")).toString(), QStringLiteral("all"));
    QVERIFY(every.value(QStringLiteral("scored_classes")).isNull());
    const QJsonObject allObjects =
        every.value(QStringLiteral("objects")).toObject().value(QStringLiteral("per_class")).toObject();
    QVERIFY2(allObjects.size() > objects.size(), qPrintable(QJsonDocument(allObjects).toJson()));
  }
};

QTEST_GUILESS_MAIN(TestEvalPlots)
#include "test_eval_plots.moc"
