// Autosave and crash recovery, saving in the dataset layout, LAS export, and atomic saves under SIGKILL.
#include <QCoreApplication>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <random>
#include <set>

#include "lidarbench/atomic_file.h"
#include "lidarbench/dataset.h"
#include "lidarbench/edit/edit_history.h"
#include "lidarbench/edit/recovery.h"
#include "lidarbench/error.h"
#include "lidarbench/io/formats.h"

using namespace lb;
namespace fs = std::filesystem;

namespace {

constexpr size_t kChildPoints = 200000;  // 800 kB per file: a save takes long enough to be killed inside

Frame line(size_t n, int64_t index = 0) {
  Frame f;
  for (size_t i = 0; i < n; ++i) f.push(static_cast<float>(i) * 0.1f, 1, 2);
  f.index = index;
  return f;
}

// Child mode: save label files and recovery files in a loop, each version uniform (every value = version).
int childSaveLoop(const std::string& dir) {
  const Frame f = line(kChildPoints, 3);
  RecoveryStore store(dir + "/recovery");
  for (uint32_t version = 1;; ++version) {
    FrameLabels labels;
    labels.points.assign(kChildPoints,
                         packLabel(static_cast<uint16_t>(1 + version % 12), static_cast<uint16_t>(version)));
    saveLabelFile(dir + "/labels.label", labels.points);
    LabelDocument doc(f, labels);
    store.save(dir + "/dataset", doc);
  }
}

bool uniform(const std::vector<uint32_t>& v) {
  return !v.empty() && std::all_of(v.begin(), v.end(), [&](uint32_t x) { return x == v[0]; });
}

}  // namespace

class TestAutosave : public QObject {
  Q_OBJECT

 private slots:
  void recoveryRoundTrip() {
    QTemporaryDir tmp;
    RecoveryStore store(tmp.path().toStdString() + "/rec");
    QVERIFY(store.entries().empty());
    const Frame f = line(5, 7);
    Object o;
    o.id = 2;
    o.classId = kIdlerSupport;
    o.centroid = {1.25, -2.5, 0.1};
    o.min = {1, -3, 0};
    o.max = {1.5, -2, 0.2};
    o.yawDeg = 12.5;
    o.score = 0.75;
    const FrameLabels labels{{0, packLabel(1, 0), packLabel(2, 2), packLabel(2, 2), 0xFFFFFFFFu}, {o}};
    const LabelDocument doc(f, labels);
    const std::string dataset = tmp.path().toStdString() + "/ds";
    store.save(dataset, doc);
    store.save(tmp.path().toStdString() + "/other", LabelDocument(line(2, 0), {}));
    const auto all = store.entries();
    QCOMPARE(all.size(), size_t(2));
    const auto mine = store.entriesFor(dataset);
    QCOMPARE(mine.size(), size_t(1));
    QCOMPARE(mine[0].frame, int64_t(7));
    QCOMPARE(mine[0].points, int64_t(5));
    QCOMPARE(mine[0].dataset, fs::absolute(dataset).lexically_normal().string());
    QVERIFY(mine[0].error.empty());
    QVERIFY(!mine[0].savedAt.empty());
    QCOMPARE(mine[0].path, store.pathFor(dataset, 7));
    QCOMPARE(store.load(mine[0], 5), labels);
    QVERIFY_THROWS_EXCEPTION(Error, store.load(mine[0], 6));
    store.discard(dataset, 7);
    QVERIFY(store.entriesFor(dataset).empty());
    store.discardAll(tmp.path().toStdString() + "/other");
    QVERIFY(store.entries().empty());
  }

  void damagedRecoveryFilesAreReported() {
    QTemporaryDir tmp;
    RecoveryStore store(tmp.path().toStdString());
    const std::string ds = tmp.path().toStdString() + "/ds";
    store.save(ds, LabelDocument(line(3, 0), {}));
    const std::string path = store.pathFor(ds, 0);
    std::vector<uint8_t> bytes = readFileBytes(path);
    bytes.pop_back();  // a truncated file (cannot happen with atomic writes, but a disk can lie)
    writeFileAtomic(path, bytes);
    writeFileAtomic(fs::path(path).parent_path().string() + "/frame_000001.recovery", std::string("garbage"));
    const auto entries = store.entries();
    QCOMPARE(entries.size(), size_t(2));
    for (const RecoveryEntry& e : entries) QVERIFY2(!e.error.empty(), e.path.c_str());
    QVERIFY_THROWS_EXCEPTION(Error, store.load(entries[0]));
  }

  void autosaverIntervalFlushAndSave() {
    QTemporaryDir tmp;
    RecoveryStore store(tmp.path().toStdString());
    const std::string ds = tmp.path().toStdString() + "/ds";
    Autosaver saver(store, ds, std::chrono::seconds(30));
    const Frame f = line(4, 2);
    LabelDocument doc(f, {});
    EditHistory h(doc);
    using Clock = Autosaver::Clock;
    const Clock::time_point t0 = Clock::now();
    QVERIFY(!saver.tick(doc, t0));  // nothing changed
    h.push(assignClassEdit({0}, 1, AssignMode::Overwrite));
    QVERIFY(saver.tick(doc, t0));  // first change: written
    QCOMPARE(store.entriesFor(ds).size(), size_t(1));
    h.push(assignClassEdit({1}, 1, AssignMode::Overwrite));
    QVERIFY(!saver.tick(doc, t0 + std::chrono::seconds(10)));  // within the interval
    QVERIFY(saver.tick(doc, t0 + std::chrono::seconds(31)));
    QCOMPARE(store.load(store.entriesFor(ds)[0], 4).points[1], packLabel(1, 0));
    QVERIFY(!saver.tick(doc, t0 + std::chrono::seconds(90)));  // unchanged since
    h.push(assignClassEdit({2}, 1, AssignMode::Overwrite));
    QVERIFY(saver.flush(doc));  // frame change / quit: at once
    QVERIFY(!saver.flush(doc));
    QCOMPARE(store.load(store.entriesFor(ds)[0], 4).points[2], packLabel(1, 0));

    // Saving to the dataset removes the recovery file and makes the document clean.
    const std::string root = tmp.path().toStdString() + "/dsroot";
    saveDocument(root, f, doc, ClassTable::builtin(), &saver);
    QVERIFY(!doc.dirty());
    QVERIFY(store.entriesFor(ds).empty());
    auto loaded = loadDatasetLabels(root, 2, f, ClassTable::builtin());
    QVERIFY(loaded);
    QCOMPARE(loaded->points, doc.labels().points);
    QVERIFY(fs::exists(root + "/objects/frame_000002.yaml"));
    QVERIFY(fs::exists(root + "/classes.yaml"));
    QVERIFY(!saver.flush(doc));  // clean: nothing to recover
    QVERIFY_THROWS_EXCEPTION(Error, saveDocument(root, line(5, 2), doc, ClassTable::builtin()));
  }

  void recoveryOfferAfterACrash() {
    // Session 1 edits and autosaves, then "crashes" (no save). Session 2 finds the entry and restores it.
    QTemporaryDir tmp;
    const std::string ds = tmp.path().toStdString() + "/ds";
    const Frame f = line(6, 0);
    {
      RecoveryStore store(tmp.path().toStdString() + "/rec");
      Autosaver saver(store, ds, std::chrono::milliseconds(0));
      LabelDocument doc(f, {});
      EditHistory h(doc);
      h.push(createObjectEdit(f, doc, {1, 2, 3}, kObstacle));
      QVERIFY(saver.tick(doc));
    }
    RecoveryStore store(tmp.path().toStdString() + "/rec");
    const auto offer = store.entriesFor(ds);
    QCOMPARE(offer.size(), size_t(1));
    LabelDocument restored(f, store.load(offer[0], static_cast<int64_t>(f.size())));
    restored.markUnsaved();
    QVERIFY(restored.dirty());
    QCOMPARE(restored.labels().objects.size(), size_t(1));
    QCOMPARE(restored.labels().points[2], packLabel(kObstacle, 1));
  }

  void defaultDirectoryFollowsTheEnvironment() {
    qputenv("LB_RECOVERY_DIR", "/tmp/lb-recovery-test");
    QCOMPARE(RecoveryStore::defaultDirectory(), std::string("/tmp/lb-recovery-test"));
    qunsetenv("LB_RECOVERY_DIR");
    QVERIFY(QString::fromStdString(RecoveryStore::defaultDirectory())
                .endsWith(QLatin1String("/lidarbench/recovery")));
  }

  void lasExportCarriesTheClassification() {
    QTemporaryDir tmp;
    Frame f = line(4);
    f.origin = {500000, 5700000, 100};
    const FrameLabels labels{{packLabel(kGround, 0), packLabel(kPowerLine, 3), packLabel(kVegetation, 0), 0},
                             {}};
    const std::string path = tmp.path().toStdString() + "/labels.las";
    exportLabelsAsLas(path, f, labels);
    const Frame back = readFrameFile(path);
    QVERIFY(back.has(Frame::kLabels));
    QCOMPARE(back.size(), size_t(4));
    QCOMPARE(labelClass(back.labels[0]), uint16_t(kGround));
    QCOMPARE(labelClass(back.labels[1]), uint16_t(kPowerLine));
    QCOMPARE(labelClass(back.labels[2]), uint16_t(kVegetation));
    QCOMPARE(labelClass(back.labels[3]), uint16_t(kUnlabeled));
    QVERIFY_THROWS_EXCEPTION(Error, exportLabelsAsLas(path, f, FrameLabels{{1}, {}}));
  }

  void atomicSaveSurvivesSigkill() {
    // A child saves in a loop; it is killed at random moments. Every file found is a whole version.
    QTemporaryDir tmp;
    std::mt19937 rng(12345);
    std::set<uint32_t> versions;
    int kills = 0;
    for (int round = 0; round < 12; ++round) {
      const std::string dir = tmp.path().toStdString() + "/round" + std::to_string(round);
      makeDirectories(dir);
      QProcess child;
      child.start(QCoreApplication::applicationFilePath(),
                  {QStringLiteral("--child-save"), QString::fromStdString(dir)});
      QVERIFY(child.waitForStarted(10000));
      // Let it write once, then kill it somewhere in a later save (a save takes tens of milliseconds).
      for (int i = 0; i < 2000 && !fs::exists(dir + "/labels.label"); ++i) QTest::qWait(2);
      QTest::qWait(static_cast<int>(rng() % 250));
      child.kill();  // SIGKILL
      QVERIFY(child.waitForFinished(10000));
      QCOMPARE(child.exitStatus(), QProcess::CrashExit);
      ++kills;
      const std::vector<uint32_t> labels = loadLabelFile(dir + "/labels.label", kChildPoints);
      QVERIFY2(uniform(labels), "torn label file");
      versions.insert(labels[0]);
      RecoveryStore store(dir + "/recovery");
      for (const RecoveryEntry& e : store.entries()) {
        QVERIFY2(e.error.empty(), e.error.c_str());
        QVERIFY2(uniform(store.load(e, kChildPoints).points), "torn recovery file");
      }
    }
    QCOMPARE(kills, 12);
    QVERIFY(versions.size() >= 2);  // the child really was killed at different moments
  }
};

int main(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[1]) == "--child-save") return childSaveLoop(argv[2]);
  QCoreApplication app(argc, argv);
  TestAutosave test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_autosave.moc"
