// The Nebula VLS-128 bag in tests/data/rosbag2 (oracle facts in tests/data/README.md): the sqlite3 reader's
// messages, times and packet counts, and the decoded frame against the cloud Nebula wrote.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "bag/bag_reader.h"
#include "bag/bag_source.h"
#include "bag/ros_messages.h"
#include "lidarbench/io/formats.h"
#include "test_support.h"

using namespace lb;

namespace {

std::string bagDir() {
  const std::string meta = test::testData("rosbag2/vls128/metadata.yaml");
  return meta.empty() ? std::string() : meta.substr(0, meta.size() - std::string("/metadata.yaml").size());
}

// Distance from each reference point to its nearest point of `cloud` (capped at `cap`), via a hash grid.
std::vector<double> nearestDistances(const Frame& reference, const Frame& cloud, double cap) {
  const double cell = cap;
  struct Key {
    int64_t x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    size_t operator()(const Key& k) const {
      return std::hash<int64_t>()(k.x * 73856093 ^ k.y * 19349663 ^ k.z * 83492791);
    }
  };
  const auto keyOf = [&](double x, double y, double z) {
    return Key{int64_t(std::floor(x / cell)), int64_t(std::floor(y / cell)), int64_t(std::floor(z / cell))};
  };
  std::unordered_map<Key, std::vector<uint32_t>, Hash> grid;
  for (uint32_t i = 0; i < cloud.size(); ++i) grid[keyOf(cloud.x[i], cloud.y[i], cloud.z[i])].push_back(i);
  std::vector<double> out;
  out.reserve(reference.size());
  for (size_t i = 0; i < reference.size(); ++i) {
    const Key k = keyOf(reference.x[i], reference.y[i], reference.z[i]);
    double best = cap * cap;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(Key{k.x + dx, k.y + dy, k.z + dz});
          if (it == grid.end()) continue;
          for (uint32_t j : it->second) {
            const double ex = cloud.x[j] - reference.x[i], ey = cloud.y[j] - reference.y[i],
                         ez = cloud.z[j] - reference.z[i];
            best = std::min(best, ex * ex + ey * ey + ez * ez);
          }
        }
    out.push_back(std::sqrt(best));
  }
  std::sort(out.begin(), out.end());
  return out;
}

double fractionWithin(const std::vector<double>& sorted, double d) {
  return double(std::upper_bound(sorted.begin(), sorted.end(), d) - sorted.begin()) / double(sorted.size());
}

}  // namespace

class TestBagVls128 : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void sqliteOracleFacts() {
    const std::string dir = bagDir();
    QVERIFY2(!dir.empty(), "tests/data/rosbag2/vls128 is missing");
    for (const std::string& path : {dir, dir + "/1614315746471294674_0.db3"}) {
      auto reader = bag::openBagReader(path);
      QCOMPARE(reader->storage(), std::string("sqlite3"));
      QCOMPARE(reader->topics().size(), size_t(1));
      const bag::BagTopic& t = reader->topics().front();
      QCOMPARE(t.name, std::string("/velodyne_packets"));
      QCOMPARE(t.type, std::string(bag::kVelodyneScanType));
      QCOMPARE(t.messages, int64_t(4));
      const auto refs = reader->messages(t.name);
      QCOMPARE(refs.size(), size_t(4));
      const int64_t times[4] = {1585897255313147068, 1585897255376374245, 1585897255476339817,
                                1585897255576312065};
      const size_t packets[4] = {383, 603, 603, 604};
      for (size_t i = 0; i < 4; ++i) {
        QCOMPARE(refs[i].logTimeNs, times[i]);
        const auto bytes = reader->read(refs[i]);
        const auto scan = bag::parseVelodyneScan(bytes);
        QCOMPARE(scan.packets.size(), packets[i]);
        for (const auto& p : scan.packets) QCOMPARE(p.data.size(), size_t(1206));
        if (i == 0) {
          QCOMPARE(scan.packets.front().stamp.sec, 1585897255);
          QCOMPARE(scan.packets.front().stamp.nanosec, 313147068u);
        }
      }
    }
  }

  void framesAndRandomAccess() {
    auto source = openSource("bag:" + bagDir() + "?model=vls128");
    QVERIFY(source->frameCount());
    QCOMPARE(*source->frameCount(), int64_t(5));  // partial, 3 rotations, the last few packets
    QCOMPARE(counterValue(source->counters(), "data_packets"), int64_t(383 + 603 + 603 + 604));
    QCOMPARE(source->sensor()->model, std::string("vls128"));
    QCOMPARE(source->sensor()->elevationsDeg.size(), size_t(128));
    const Frame a = source->readFrame(2);
    const Frame b = source->readFrame(1);
    const Frame c = source->readFrame(2);
    QCOMPARE(a.x, c.x);
    QCOMPARE(a.timeOffset, c.timeOffset);
    QVERIFY(a.size() > 200000);
    QVERIFY(!a.partial && !b.partial);
    QVERIFY(source->readFrame(0).partial);
    QVERIFY(source->readFrame(4).partial);
    // Frame time: the packet stamps (device clock of the bag's driver), rings 0-127.
    QVERIFY(std::fabs(b.timestamp - 1585897255.376) < 0.01);
    QCOMPARE(*std::max_element(a.ring.begin(), a.ring.end()), uint16_t(127));
    QVERIFY(std::is_sorted(a.timeOffset.begin(), a.timeOffset.end()));
  }

  // Done-means oracle: Nebula's frame (its settings: dual, 0.3-300 m, cut 0°). Nebula and Velodyne's ROS
  // driver interpolate the firing azimuth differently from the manual (vls128.h); with their rule
  // (interpolation=driver, the default) ≥ 99 % of Nebula's points have one of ours within 1 cm. With the
  // firing-time rule the residual is that interpolation and is reported, not asserted.
  void nebulaOracle() {
    const std::string pcd = test::testData("rosbag2/vls128_nebula_1585897255376374245.pcd");
    QVERIFY2(!pcd.empty(), "Nebula's PCD is missing");
    const Frame nebula = readFrameFile(pcd);
    QCOMPARE(nebula.size(), size_t(208680));
    SourceOptions options;
    options.returnMode = "dual";
    options.maxRange = 300.0;
    for (const std::string rule : {"", "driver", "sequence"}) {  // "": the default
      auto source = openSource("bag:" + bagDir() + (rule.empty() ? "" : "?interpolation=" + rule), options);
      // The frame that covers Nebula's: the one starting nearest to message 1's time.
      const Frame ours = source->readFrame(1);
      const std::vector<double> d = nearestDistances(nebula, ours, 0.05);
      const double within3mm = fractionWithin(d, 0.003), within1cm = fractionWithin(d, 0.01);
      const double p99 = d[size_t(0.99 * double(d.size()))];
      qInfo("interpolation=%s: %zu points (Nebula %zu); within 3 mm %.4f, within 1 cm %.4f, p99 %.4f m%s",
            rule.empty() ? "(default)" : rule.c_str(), ours.size(), nebula.size(), within3mm, within1cm, p99,
            p99 >= 0.05 ? " (capped at 5 cm)" : "");
      if (rule != "sequence") {
        QVERIFY2(within1cm >= 0.99, qPrintable(QString::number(within1cm)));
        QVERIFY(within3mm >= 0.99);
      }
    }
  }
};

QTEST_GUILESS_MAIN(TestBagVls128)
#include "test_bag_vls128.moc"
