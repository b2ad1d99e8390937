// RunningStats / TimingStats merge (the parallel mean/variance formulas) against one pass over the same
// values, and the stage order a merge of parts in frame order produces.
#include <QtTest>
#include <cmath>
#include <random>
#include <vector>

#include "lidarbench/eval/timing_stats.h"

using namespace lb;

namespace {

// Two-pass reference in long double.
struct Reference {
  long double mean = 0, var = 0;
};
Reference reference(const std::vector<double>& v) {
  Reference r;
  for (double x : v) r.mean += x;
  r.mean /= static_cast<long double>(v.size());
  for (double x : v) r.var += (x - r.mean) * (x - r.mean);
  r.var /= static_cast<long double>(v.size());
  return r;
}

bool close(double a, long double b, double rel) {
  return std::abs(static_cast<long double>(a) - b) <= rel * std::max<long double>(1e-300L, std::abs(b));
}

Result frameResult(std::vector<StageTiming> timing, std::vector<StageOutput> stages = {}) {
  Result r;
  r.timing = std::move(timing);
  r.stages = std::move(stages);
  return r;
}

}  // namespace

class TestTimingMerge : public QObject {
  Q_OBJECT

 private slots:
  void mergeOfPartsEqualsOnePass_data() {
    QTest::addColumn<double>("offset");
    QTest::addColumn<double>("scale");
    QTest::addColumn<double>("stdTolerance");  // relative
    QTest::newRow("milliseconds") << 0.0 << 5.0 << 1e-12;
    // Spread 1e-6 of the values, where a naive sum-of-squares formula loses about twelve digits.
    QTest::newRow("large offset") << 1e6 << 1.0 << 1e-8;
  }
  void mergeOfPartsEqualsOnePass() {
    QFETCH(double, offset);
    QFETCH(double, scale);
    QFETCH(double, stdTolerance);
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> values(1000);
    for (double& v : values) v = offset + scale * u(rng);
    RunningStats single;
    for (double v : values) single.add(v);
    // Uneven parts, including an empty one.
    const size_t cuts[] = {0, 1, 137, 137, 600, values.size()};
    RunningStats merged;
    for (size_t p = 0; p + 1 < std::size(cuts); ++p) {
      RunningStats part;
      for (size_t i = cuts[p]; i < cuts[p + 1]; ++i) part.add(values[i]);
      merged.merge(part);
    }
    const Reference ref = reference(values);
    QCOMPARE(merged.count(), single.count());
    QCOMPARE(merged.min(), single.min());  // exact
    QCOMPARE(merged.max(), single.max());
    QVERIFY(close(merged.mean(), ref.mean, 1e-14));
    QVERIFY(close(single.mean(), ref.mean, 1e-14));
    const long double refStd = std::sqrt(ref.var);
    QVERIFY2(close(merged.std(), refStd, stdTolerance),
             qPrintable(QString::number(merged.std() / double(refStd) - 1)));
    QVERIFY2(close(single.std(), refStd, stdTolerance),
             qPrintable(QString::number(single.std() / double(refStd) - 1)));
  }

  void mergeIsExactOnSmallIntegers() {
    // Values whose means and squared deviations are exact in binary: merge and one pass agree bit for bit.
    const std::vector<double> a{1, 3}, b{5, 7, 9, 11};
    RunningStats sa, sb, all;
    for (double v : a) sa.add(v), all.add(v);
    for (double v : b) sb.add(v), all.add(v);
    sa.merge(sb);
    QCOMPARE(sa.count(), int64_t(6));
    QCOMPARE(sa.mean(), 6.0);
    QCOMPARE(sa.mean(), all.mean());
    QCOMPARE(sa.std(), all.std());
    QCOMPARE(sa.std(), std::sqrt(70.0 / 6.0));
  }

  void emptyAndStateRoundTrip() {
    RunningStats empty, some;
    some.add(2.5);
    some.add(-1.0);
    RunningStats x = empty;
    x.merge(some);
    QCOMPARE(x.state().mean, some.state().mean);
    QCOMPARE(x.state().m2, some.state().m2);
    x.merge(empty);
    QCOMPARE(x.count(), int64_t(2));
    const RunningStats back = RunningStats::fromState(some.state());
    QCOMPARE(back.count(), some.count());
    QCOMPARE(back.mean(), some.mean());
    QCOMPARE(back.std(), some.std());
    QCOMPARE(back.min(), -1.0);
    QCOMPARE(back.max(), 2.5);
    QCOMPARE(RunningStats::fromState(empty.state()).count(), int64_t(0));
    QCOMPARE(RunningStats::fromState(empty.state()).min(), 0.0);
  }

  void timingStatsMergeKeepsOnePassOrder() {
    const std::vector<StageInfo> info{{"a", "A"}, {"b", "B"}};
    // Frame 0 runs a and other; frame 1 runs a, b, an undeclared x and other; frame 2 like frame 0.
    const Result f0 = frameResult({{"a", 1000000}, {kOtherStageId, 500000}}, {{"a", 10, {}}});
    const Result f1 = frameResult({{"a", 2000000}, {"b", 1000000}, {"x", 250000}, {kOtherStageId, 250000}},
                                  {{"a", 20, {}}, {"x", 5, {}}});
    const Result f2 = frameResult({{"a", 3000000}, {kOtherStageId, 0}}, {{"a", 30, {}}});
    TimingStats single(info), p0(info), p1(info);
    for (const Result* r : {&f0, &f1, &f2}) single.add(*r);
    p0.add(f0);
    p1.add(f1);
    p1.add(f2);
    TimingStats merged(info);
    merged.merge(p0);
    merged.merge(p1);
    QCOMPARE(merged.frames(), int64_t(3));
    QCOMPARE(merged.stages().size(), single.stages().size());
    for (size_t i = 0; i < single.stages().size(); ++i) {
      QCOMPARE(merged.stages()[i].id, single.stages()[i].id);
      QCOMPARE(merged.stages()[i].ms.count(), single.stages()[i].ms.count());
      QCOMPARE(merged.stages()[i].ms.mean(), single.stages()[i].ms.mean());
    }
    // The undeclared stage goes before "other", which stays last.
    QCOMPARE(single.stages().back().id, std::string(kOtherStageId));
    QCOMPARE(single.stages()[2].id, std::string("x"));
    QCOMPARE(merged.total().mean(), single.total().mean());
    QCOMPARE(merged.total().max(), 3.5);  // frame 1: 2 + 1 + 0.25 + 0.25 ms
    QCOMPARE(merged.pointCounts().size(), size_t(2));
    QCOMPARE(merged.pointCounts()[0].points.mean(), 20.0);
    QCOMPARE(merged.labelOf(kOtherStageId), std::string("Other (outside named stages)"));
  }
};

QTEST_GUILESS_MAIN(TestTimingMerge)
#include "test_timing_merge.moc"
