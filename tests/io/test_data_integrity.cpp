// tests/data integrity: every file tests/data/README.md lists with a sha256 exists and its sha256 starts
// with the listed hex, so a missing, truncated or damaged recording fails here by name rather than as an odd
// oracle mismatch somewhere else.
//
// What is read from the README: every table whose header has a "sha256" column (the first column names
// the file, relative to the folder of the enclosing "## folder/" heading unless it holds a '/'; a "bytes"
// column, when present, is checked too), and inline entries of the form "**name** (…, sha256 <hex>…)".
#include <QCryptographicHash>
#include <QFile>
#include <QRegularExpression>
#include <QtTest>

#include "test_support.h"

namespace {

struct ListedFile {
  QString path;  // relative to tests/data
  QString sha256Prefix;
  qint64 bytes = -1;  // -1: not listed
  int line = 0;       // in the README, for messages
};

QStringList cellsOf(const QString& row) {
  QString inner = row.trimmed();
  inner = inner.mid(1, inner.size() - (inner.endsWith('|') ? 2 : 1));
  QStringList cells = inner.split('|');
  for (QString& c : cells) c = c.trimmed().remove('`').remove(QStringLiteral("**"));
  return cells;
}

QString inFolder(const QString& folder, const QString& name) {
  return name.contains('/') ? name : folder + name;
}

std::vector<ListedFile> listedFiles(const QString& readme) {
  static const QRegularExpression heading(QStringLiteral("^##\\s+`?([A-Za-z0-9_.-]+/)`?\\s*$"));
  static const QRegularExpression inlineEntry(
      QStringLiteral("\\*\\*([^*]+)\\*\\*\\s*\\(([0-9,]+) bytes, sha256 ([0-9a-f]{16})"));
  std::vector<ListedFile> out;
  const QStringList lines = readme.split('\n');
  QString folder;
  int shaColumn = -1, bytesColumn = -1;
  for (int i = 0; i < lines.size(); ++i) {
    const QString line = lines[i].trimmed();
    if (const auto m = heading.match(line); m.hasMatch()) folder = m.captured(1);
    if (!line.startsWith('|')) {
      shaColumn = bytesColumn = -1;
      for (auto it = inlineEntry.globalMatch(line); it.hasNext();) {
        const auto m = it.next();
        out.push_back(
            {inFolder(folder, m.captured(1)), m.captured(3), m.captured(2).remove(',').toLongLong(), i + 1});
      }
      continue;
    }
    const QStringList cells = cellsOf(line);
    if (shaColumn < 0) {  // a table's header row
      for (int c = 0; c < cells.size(); ++c) {
        if (cells[c].startsWith(QStringLiteral("sha256"))) shaColumn = c;
        if (cells[c] == QStringLiteral("bytes")) bytesColumn = c;
      }
      if (shaColumn < 0) shaColumn = -2;  // a table without hashes: skip its rows
      continue;
    }
    if (shaColumn == -2 || cells.value(0).startsWith(QStringLiteral("---")) || shaColumn >= cells.size())
      continue;
    ListedFile f{inFolder(folder, cells[0]), cells[shaColumn], -1, i + 1};
    if (bytesColumn >= 0 && bytesColumn < cells.size())
      f.bytes = QString(cells[bytesColumn]).remove(',').toLongLong();
    out.push_back(f);
  }
  return out;
}

}  // namespace

class TestDataIntegrity : public QObject {
  Q_OBJECT
 private slots:
  void everyListedFileMatchesItsHash() {
    const QString dir = QString::fromStdString(lb::test::testDataDir());
    QFile readmeFile(dir + QStringLiteral("/README.md"));
    QVERIFY2(readmeFile.open(QIODevice::ReadOnly), qPrintable(readmeFile.fileName() + " is missing"));
    const std::vector<ListedFile> files = listedFiles(QString::fromUtf8(readmeFile.readAll()));
    // The README lists 18 files with hashes today; far fewer means the tables stopped parsing.
    QVERIFY2(files.size() >= 15,
             qPrintable(QStringLiteral("only %1 files with a sha256 found in the README").arg(files.size())));
    QStringList problems;
    for (const ListedFile& f : files) {
      const QString where = QStringLiteral("tests/data/%1 (README line %2)").arg(f.path).arg(f.line);
      static const QRegularExpression hex(QStringLiteral("^[0-9a-f]{16,64}$"));
      if (!hex.match(f.sha256Prefix).hasMatch()) {
        problems << where + QStringLiteral(": listed sha256 '%1' is not hex").arg(f.sha256Prefix);
        continue;
      }
      QFile file(dir + '/' + f.path);
      if (!file.open(QIODevice::ReadOnly)) {
        problems << where + QStringLiteral(": missing");
        continue;
      }
      if (f.bytes >= 0 && file.size() != f.bytes) {
        problems << where + QStringLiteral(": %1 bytes, listed %2").arg(file.size()).arg(f.bytes);
        continue;
      }
      QCryptographicHash hash(QCryptographicHash::Sha256);
      QVERIFY(hash.addData(&file));
      const QString actual = QString::fromLatin1(hash.result().toHex());
      if (!actual.startsWith(f.sha256Prefix))
        problems << where + QStringLiteral(": sha256 %1…, listed %2…").arg(actual.left(16), f.sha256Prefix);
    }
    qInfo("%zu files checked against tests/data/README.md", files.size());
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));
  }

  // The parser itself, on a README-shaped snippet (so a format change is caught here, not silently).
  void parsesTablesAndInlineEntries() {
    const QString text = QStringLiteral(
        "## velodyne/\n\n| file | bytes | sha256 (first 16 hex) |\n|---|---|---|\n"
        "| a.pcap | 1,000 | 0123456789abcdef |\n\n| file | points |\n|---|---|\n| b.las | 5 |\n\n"
        "## kitti/\n\n* **c.bin** (2,048 bytes, sha256 fedcba9876543210…): from …\n\n"
        "| file | sha256 (first 16 hex) |\n|---|---|\n| rosbag2/d.db3 | 00112233445566aa |\n");
    const std::vector<ListedFile> f = listedFiles(text);
    QCOMPARE(f.size(), size_t(3));
    QCOMPARE(f[0].path, QStringLiteral("velodyne/a.pcap"));
    QCOMPARE(f[0].bytes, qint64(1000));
    QCOMPARE(f[0].sha256Prefix, QStringLiteral("0123456789abcdef"));
    QCOMPARE(f[1].path, QStringLiteral("kitti/c.bin"));
    QCOMPARE(f[1].bytes, qint64(2048));
    QCOMPARE(f[2].path, QStringLiteral("rosbag2/d.db3"));
    QCOMPARE(f[2].bytes, qint64(-1));
  }
};

QTEST_GUILESS_MAIN(TestDataIntegrity)
#include "test_data_integrity.moc"
