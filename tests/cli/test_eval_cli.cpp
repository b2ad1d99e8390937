// lidarbench-cli eval / bench on labeled datasets built here (frames + labels + objects through
// DatasetWriter), with a detector plugin of our own whose results are known exactly.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "lidarbench/dataset.h"
#include "test_support.h"

using namespace lb;

namespace {

// Four 64-point cubes (0.3 m, standing on the ground at z = -1.45 in sensor coordinates):
//   A (3, 0)  intensity 1, labeled idler_support #1      -> detected: TP
//   B (5, 1)  intensity 2, labeled idler_support #2      -> detected: TP
//   C (8, 0)  intensity 0, labeled idler_support #3      -> not detected: FN
//   D (4, -2) intensity 9, labeled wall (no object)      -> detected as idler_support: FP
// plus a 20 x 20 ground grid. Frame i is shifted by 0.1 i m along x.
struct Scene {
  Frame frame;
  FrameLabels labels;
};

Scene makeFrame(int64_t index) {
  Scene s;
  Frame& f = s.frame;
  f.attributes = Frame::kIntensity;
  const float shift = 0.1f * static_cast<float>(index);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      f.push(0.5f + 0.5f * i + shift, -5.0f + 0.5f * j, -1.45f, 0.0f);
      s.labels.points.push_back(packLabel(kGround, 0));
    }
  struct Cube {
    float x, y, intensity;
    uint16_t cls, instance;
  };
  const Cube cubes[] = {{3, 0, 1, kIdlerSupport, 1},
                        {5, 1, 2, kIdlerSupport, 2},
                        {8, 0, 0, kIdlerSupport, 3},
                        {4, -2, 9, kWall, 0}};
  for (const Cube& c : cubes) {
    std::vector<uint32_t> members;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        for (int k = 0; k < 4; ++k) {
          members.push_back(static_cast<uint32_t>(f.size()));
          f.push(c.x + shift - 0.15f + 0.1f * a, c.y - 0.15f + 0.1f * b, -1.45f + 0.2f * k, c.intensity);
          s.labels.points.push_back(packLabel(c.cls, c.instance));
        }
    if (c.instance) s.labels.objects.push_back(objectFromPoints(f, members, c.cls, c.instance));
  }
  f.index = index;
  return s;
}

// kind: "full" (frames, labels, sensor.yaml), "frames" (frames only), "labels" (labels only).
void writeDataset(const std::string& root, const std::string& kind) {
  DatasetWriter w(root, ClassTable::builtin());
  for (int64_t i = 0; i < 3; ++i) {
    const Scene s = makeFrame(i);
    if (kind != "labels") w.writeFrame(i, s.frame, FileFormat::KittiBin);
    if (kind != "frames") w.writeLabels(i, s.frame, s.labels);
  }
  if (kind == "full") {
    SensorSetup sensor;
    sensor.model = "vlp16";
    sensor.pose = {0, 0, 1.45, 0, 0, 0};
    w.writeSensor(sensor);
  }
  w.commit();
}

// The total is the whole call: at least the sum of the named stages, and "other" (the last row) is the
// difference (means over the same frames add up; checked with a rounding margin, never a speed bound).
void checkTotalIsWholeCall(const QJsonObject& timing) {
  const QJsonArray stages = timing["stages"].toArray();
  QVERIFY(!stages.isEmpty());
  QCOMPARE(stages.last().toObject()["id"].toString(), QStringLiteral("other"));
  double named = 0;
  for (qsizetype i = 0; i + 1 < stages.size(); ++i) named += stages[i].toObject()["mean_ms"].toDouble();
  const double total = timing["total"].toObject()["mean_ms"].toDouble();
  const double other = stages.last().toObject()["mean_ms"].toDouble();
  QVERIFY2(total >= named - 1e-9, qPrintable(QStringLiteral("total %1 < stages %2").arg(total).arg(named)));
  QVERIFY2(std::abs(other - (total - named)) <= 1e-9 + 1e-9 * total,
           qPrintable(QStringLiteral("other %1 != total %2 - stages %3").arg(other).arg(total).arg(named)));
}

QJsonObject parseJson(const QString& text) {
  QJsonParseError err{};
  const QJsonDocument d = QJsonDocument::fromJson(text.toUtf8(), &err);
  if (err.error != QJsonParseError::NoError) qWarning() << "bad JSON:" << err.errorString() << text.left(400);
  return d.object();
}

QJsonObject objectCounts(const QJsonObject& report, const char* cls) {
  return report["objects"].toObject()["per_class"].toObject()[QLatin1String(cls)].toObject();
}

}  // namespace

class TestEvalCli : public QObject {
  Q_OBJECT

  QTemporaryDir tmp_;
  QString full_, frames_, labels_;

  test::ProcessResult cli(const QStringList& args) {
    test::ProcessResult r = test::runCli(args);
    if (r.exitCode != 0) qInfo() << "exit" << r.exitCode << r.err;
    return r;
  }

 private slots:
  void initTestCase() {
    qputenv("LB_PLUGIN_PATH", LB_TEST_PLUGIN_DIR);
    full_ = tmp_.path() + "/full";
    frames_ = tmp_.path() + "/frames";
    labels_ = tmp_.path() + "/labels";
    writeDataset(full_.toStdString(), "full");
    writeDataset(frames_.toStdString(), "frames");
    writeDataset(labels_.toStdString(), "labels");
  }

  void evalWritesEveryReport() {
    const QString json = tmp_.path() + "/r.json", csv = tmp_.path() + "/r.csv", md = tmp_.path() + "/r.md";
    const auto r =
        cli({"eval", "test.intensity_objects", full_, "--json", json, "--csv", csv, "--markdown", md});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains(QLatin1String("idler_support")));
    QVERIFY(r.out.contains(QLatin1String("group")));

    QFile jf(json);
    QVERIFY(jf.open(QIODevice::ReadOnly));
    const QJsonObject rep = parseJson(QString::fromUtf8(jf.readAll()));
    QCOMPARE(rep["algorithm"].toString(), QStringLiteral("test.intensity_objects"));
    QCOMPARE(rep["version"].toString(), QStringLiteral("0.1.0"));
    QCOMPARE(rep["source"].toString(), full_);
    QCOMPARE(rep["frames"].toInt(), 3);
    QCOMPARE(rep["match_radius"].toDouble(), 0.25);
    QCOMPARE(rep["parameters"].toObject()["class_id"].toInt(), 2);
    const QJsonObject idler = objectCounts(rep, "idler_support");
    QCOMPARE(idler["tp"].toInt(), 6);
    QCOMPARE(idler["fn"].toInt(), 3);
    QCOMPARE(idler["fp"].toInt(), 3);
    QCOMPARE(idler["tp_pct"].toDouble(), 50.0);
    QCOMPARE(idler["fn_pct"].toDouble(), 25.0);
    QCOMPARE(idler["fp_pct"].toDouble(), 25.0);
    const QJsonObject pts = rep["points"].toObject()["per_class"].toObject();
    const QJsonObject pi = pts["idler_support"].toObject();
    QCOMPARE(pi["tp"].toInt(), 384);  // A and B, 64 points each, 3 frames
    QCOMPARE(pi["fp"].toInt(), 192);  // D
    QCOMPARE(pi["fn"].toInt(), 192);  // C
    QCOMPARE(pi["precision"].toDouble(), 2.0 / 3.0);
    QCOMPARE(pts["ground"].toObject()["fn"].toInt(), 1200);
    QVERIFY(pts["ground"].toObject()["precision"].isNull());
    QVERIFY(pts["wall"].toObject()["precision"].isNull());
    const QJsonArray stages = rep["timing"].toObject()["stages"].toArray();
    QCOMPARE(stages.size(), 3);
    QCOMPARE(stages[0].toObject()["id"].toString(), QStringLiteral("group"));
    QCOMPARE(stages[1].toObject()["id"].toString(), QStringLiteral("fit"));
    QCOMPARE(stages[2].toObject()["id"].toString(), QStringLiteral("other"));
    QCOMPARE(stages[2].toObject()["label"].toString(), QStringLiteral("Other (outside named stages)"));
    checkTotalIsWholeCall(rep["timing"].toObject());
    const QJsonArray counts = rep["point_counts"].toArray();
    QCOMPARE(counts[0].toObject()["mean"].toDouble(), 192.0);  // grouped points: A, B, D
    QCOMPARE(counts[1].toObject()["mean"].toDouble(), 3.0);    // objects

    QFile cf(csv);
    QVERIFY(cf.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(cf.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 4);
    QCOMPARE(lines[0], QStringLiteral("frame,time_ms,group_ms,fit_ms,other_ms,tp,fp,fn"));
    for (int i = 1; i <= 3; ++i) {
      const QStringList cells = lines[i].split(',');
      QCOMPARE(cells.size(), 8);
      QCOMPARE(cells[0], QString::number(i - 1));
      QVERIFY(cells[1].toDouble() >= 0);
      // Per frame: the whole call = named stages + other, so it is at least the named stages.
      const double named = cells[2].toDouble() + cells[3].toDouble();
      QVERIFY2(cells[1].toDouble() >= named - 1e-9, qPrintable(lines[i]));
      QVERIFY2(std::abs(cells[1].toDouble() - named - cells[4].toDouble()) < 1e-6, qPrintable(lines[i]));
      QVERIFY(lines[i].endsWith(QLatin1String(",2,1,1")));  // object level: the plugin detects objects
    }

    QFile mf(md);
    QVERIFY(mf.open(QIODevice::ReadOnly));
    const QString mdText = QString::fromUtf8(mf.readAll());
    QVERIFY(mdText.contains(QLatin1String("| idler_support | 6 | 3 | 3 | 12 | 50.0 | 25.0 | 25.0 |")));
    QVERIFY(mdText.contains(QLatin1String("| group | Group by intensity |")));
  }

  void jsonToStandardOutput() {
    const auto r = cli({"eval", "test.intensity_objects", full_, "--json", "-"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(parseJson(r.out)["frames"].toInt(), 3);  // nothing but the JSON on stdout
  }

  void regionsOfInterest() {
    auto r = cli({"eval", "test.intensity_objects", full_, "--roi", "range:0-6", "--json", "-"});
    QCOMPARE(r.exitCode, 0);
    QJsonObject rep = parseJson(r.out);
    QCOMPARE(rep["roi"].toArray(), QJsonArray({QStringLiteral("range:0-6")}));
    QJsonObject k = objectCounts(rep, "idler_support");
    QCOMPARE(k["tp"].toInt(), 6);
    QCOMPARE(k["fn"].toInt(), 0);  // C at 8 m is outside
    QCOMPARE(k["fp"].toInt(), 3);
    // Points: C's points are outside too.
    QCOMPARE(rep["points"].toObject()["per_class"].toObject()["idler_support"].toObject()["fn"].toInt(), 0);

    // channels>=3 with the dataset's sensor.yaml (VLP-16 level at 1.45 m): B at 5 m sees 4 lasers, D at
    // 4.5 m sees 3, A at 3 m only 1, C at 8 m 2.
    r = cli({"eval", "test.intensity_objects", full_, "--roi", "channels>=3", "--json", "-"});
    QCOMPARE(r.exitCode, 0);
    k = objectCounts(parseJson(r.out), "idler_support");
    QCOMPARE(k["tp"].toInt(), 3);
    QCOMPARE(k["fn"].toInt(), 0);
    QCOMPARE(k["fp"].toInt(), 3);
    // The same from --sensor/--pose on a dataset that has no sensor.yaml, intersected with a box.
    r = cli({"eval", "test.intensity_objects", frames_, "--labels", labels_, "--sensor", "vlp16", "--pose",
             "0,0,1.45,0,0,0", "--roi", "channels>=3", "--roi", "box:-10,0,-10,10,10,10", "--json", "-"});
    QCOMPARE(r.exitCode, 0);
    rep = parseJson(r.out);
    k = objectCounts(rep, "idler_support");
    QCOMPARE(k["tp"].toInt(), 3);  // B (y = 1)
    QCOMPARE(k["fp"].toInt(), 0);  // D (y = -2) is outside the box
    QCOMPARE(rep["roi"].toArray().size(), 2);
    // A taller segment lets more lasers cross at A's 3 m.
    r = cli({"eval", "test.intensity_objects", full_, "--roi", "channels>=3", "--channel-segment", "0,2.5",
             "--json", "-"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(objectCounts(parseJson(r.out), "idler_support")["tp"].toInt(), 6);
  }

  void matchRadius() {
    auto r = cli({"eval", "test.intensity_objects", full_, "--set", "offset=0.3", "--json", "-"});
    QCOMPARE(r.exitCode, 0);
    QJsonObject k = objectCounts(parseJson(r.out), "idler_support");
    QCOMPARE(k["tp"].toInt(), 0);
    QCOMPARE(k["fn"].toInt(), 9);
    QCOMPARE(k["fp"].toInt(), 9);
    r = cli({"eval", "test.intensity_objects", full_, "--set", "offset=0.3", "--match-radius", "0.5",
             "--json", "-"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject rep = parseJson(r.out);
    QCOMPARE(rep["match_radius"].toDouble(), 0.5);
    QCOMPARE(objectCounts(rep, "idler_support")["tp"].toInt(), 6);
  }

  void labelsFromAnotherRoot() {
    auto r = cli({"eval", "test.intensity_objects", frames_, "--labels", labels_, "--json", "-"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(objectCounts(parseJson(r.out), "idler_support")["tp"].toInt(), 6);
    r = test::runCli({"eval", "test.intensity_objects", frames_});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(QLatin1String("frame 0 has no labels")), qPrintable(r.err));
    r = test::runCli({"eval", "test.intensity_objects", frames_, "--labels", tmp_.path() + "/nothing"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(QLatin1String("not a labeled dataset root")), qPrintable(r.err));
  }

  void pointLevelCsvForAGroundPlugin() {
    const auto r = cli({"eval", "ground.z_threshold", full_, "--csv", "-"});
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = r.out.split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 4);
    QCOMPARE(lines[0], QStringLiteral("frame,time_ms,threshold_ms,other_ms,tp,fp,fn"));
    // Main class ground (the plugin's category): 400 ground points found, the 256 cube points are all
    // below z_max = -0.44 and so wrongly ground.
    for (int i = 1; i <= 3; ++i)
      QVERIFY2(lines[i].endsWith(QLatin1String(",400,256,0")), qPrintable(lines[i]));
  }

  void usageErrors_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("message");
    const QString ds = QStringLiteral("@full");
    QTest::newRow("bad roi") << QStringList{"--roi", "box:1,2"} << 2 << "--roi 'box:1,2'";
    QTest::newRow("radius") << QStringList{"--match-radius", "0"} << 2 << "--match-radius";
    QTest::newRow("radius text") << QStringList{"--match-radius", "x"} << 2 << "--match-radius";
    QTest::newRow("segment") << QStringList{"--channel-segment", "1,0"} << 2 << "--channel-segment";
    QTest::newRow("sensor") << QStringList{"--sensor", "nope"} << 2 << "unknown sensor 'nope'";
    QTest::newRow("pose") << QStringList{"--sensor", "vlp16", "--pose", "1,2"} << 2 << "--pose";
    QTest::newRow("channels without sensor")
        << QStringList{"@frames", "--labels", "@labels", "--roi", "channels>=3"} << 2 << "--sensor NAME";
    QTest::newRow("unknown option") << QStringList{"--bogus"} << 2 << "bogus";
    QTest::newRow("unknown algorithm") << QStringList{"@algo:no.such"} << 2 << "no.such";
  }
  void usageErrors() {
    QFETCH(QStringList, args);
    QFETCH(int, code);
    QFETCH(QString, message);
    QString algo = QStringLiteral("test.intensity_objects"), source = full_;
    QStringList rest;
    for (const QString& a : args) {
      if (a == QLatin1String("@frames"))
        source = frames_;
      else if (a == QLatin1String("@labels"))
        rest << labels_;
      else if (a.startsWith(QLatin1String("@algo:")))
        algo = a.mid(6);
      else
        rest << a;
    }
    const auto r = test::runCli(QStringList{"eval", algo, source} + rest);
    QCOMPARE(r.exitCode, code);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QCOMPARE(r.err.count('\n'), 1);  // one clear line
    QVERIFY(r.out.isEmpty());
  }

  void missingSourceIsUsage() {
    const auto r = test::runCli({"eval", "test.intensity_objects"});
    QCOMPARE(r.exitCode, 2);
    const auto b = test::runCli({"bench", "test.intensity_objects", full_, "--repeat", "0"});
    QCOMPARE(b.exitCode, 2);
  }

  void benchRepeats() {
    auto r = cli({"bench", "test.intensity_objects", full_, "--repeat", "3", "--json", "-"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject rep = parseJson(r.out);
    QStringList keys = rep.keys();
    keys.sort();
    QStringList expected{"algorithm", "parameters", "frames", "repeat", "points_per_frame", "timing", "cpu"};
    expected.sort();
    QCOMPARE(keys, expected);
    QCOMPARE(rep["frames"].toInt(), 3);
    QCOMPARE(rep["repeat"].toInt(), 3);
    QCOMPARE(rep["points_per_frame"].toDouble(), 656.0);
    const QJsonArray stages = rep["timing"].toObject()["stages"].toArray();
    QCOMPARE(stages.size(), 3);
    checkTotalIsWholeCall(rep["timing"].toObject());
    // Processor time beside the wall time, same shape as the total.
    const QJsonObject cpu = rep["cpu"].toObject();
    for (const char* k : {"min_ms", "max_ms", "mean_ms", "std_ms"}) QVERIFY2(cpu[k].isDouble(), k);
    QVERIFY(cpu["min_ms"].toDouble() >= 0 && cpu["min_ms"].toDouble() <= cpu["max_ms"].toDouble());
    r = cli({"bench", "test.intensity_objects", full_, "--frames", "2"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains(QLatin1String("2 frames x 1 runs")), qPrintable(r.out));
    QVERIFY2(r.out.contains(QLatin1String("processor time:")), qPrintable(r.out));
    QVERIFY2(r.out.contains(QLatin1String("Other (outside named stages)")), qPrintable(r.out));
    QVERIFY(r.out.contains(QLatin1String("frames/s")));
  }
};

QTEST_GUILESS_MAIN(TestEvalCli)
#include "test_eval_cli.moc"
