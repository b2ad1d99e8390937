// The sweep engine's pieces without plugins: --vary / --search / --objective parsing against a schema, and
// the StageCache (computed once per frame and key, timings replayed, no reuse without declared keys).
#include <QtTest>
#include <atomic>
#include <thread>

#include "lidarbench/error.h"
#include "lidarbench/tune/stage_cache.h"
#include "lidarbench/tune/sweep.h"
#include "test_support.h"

using namespace lb;

namespace {

ParameterSchema schema() {
  ParameterSpec d;
  d.key = "d";
  d.label = "D";
  d.type = ParameterSpec::Type::Double;
  d.defaultValue = 0.5;
  d.min = 0;
  d.max = 1;
  d.step = 0.01;
  ParameterSpec i = d;
  i.key = "i";
  i.type = ParameterSpec::Type::Int;
  i.defaultValue = int64_t(3);
  i.max = 10;
  i.step = 1;
  ParameterSpec c;
  c.key = "c";
  c.label = "C";
  c.type = ParameterSpec::Type::Choice;
  c.defaultValue = std::string("a");
  c.choices = {"a", "b"};
  return ParameterSchema({d, i, c});
}

PluginInfo plugin() {
  PluginInfo info;
  info.id = "test";
  info.schema = schema();
  info.stages = {{"one", "One", {"d"}, true}, {"two", "Two", {"i"}, true}, {"three", "Three"}};
  return info;
}

}  // namespace

class TestSweepSpec : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void rangesAndLists() {
    const tune::VariedParameter r = tune::parseVary("d=0.1:0.3:0.1", schema());
    QCOMPARE(r.values.size(), size_t(3));
    QCOMPARE(std::get<double>(r.values[2]), 0.3);  // not 0.30000000000000004
    QVERIFY(r.range);
    const tune::VariedParameter l = tune::parseVary("i=2,4,8", schema());
    QCOMPARE(std::get<int64_t>(l.values[1]), int64_t(4));
    const tune::VariedParameter c = tune::parseVary("c=b,a", schema());
    QCOMPARE(std::get<std::string>(c.values[0]), std::string("b"));
    QVERIFY(test::errorOf([&] { tune::parseVary("d=0.2", schema(), {r}); }).contains("varied twice"));
  }

  void searchAndObjective() {
    QCOMPARE(tune::parseSearchMode("random:7").samples, int64_t(7));
    QCOMPARE(tune::parseSearchMode("random:7:3").seed, uint64_t(3));
    QCOMPARE(tune::parseSearchMode("refine").kind, tune::SearchMode::Kind::Refine);
    for (const char* bad : {"random", "random:0", "random:x", "grids", ""})
      QVERIFY2(test::errorOf([&] { tune::parseSearchMode(bad); }).contains("--search"), bad);
    const tune::Objective o = tune::parseObjective("objects.accuracy:idler_support", ClassTable::builtin());
    QCOMPARE(o.classId, uint16_t(kIdlerSupport));
    QCOMPARE(o.text(), std::string("objects.accuracy:idler_support"));
    QVERIFY(test::errorOf([] {
              tune::parseObjective("objects.recall:ground", ClassTable::builtin());
            }).contains("expected"));
    QVERIFY(test::errorOf([] {
              tune::parseObjective("points.f1:nosuch", ClassTable::builtin());
            }).contains("not a class"));
    tune::Scores s;
    s.objects[kIdlerSupport] = ObjectCounts{6, 2, 2};
    QCOMPARE(*tune::objectiveValue(o, s), 0.6);
    QVERIFY(!tune::objectiveValue(tune::parseObjective("points.iou:ground", ClassTable::builtin()), s));
  }

  void stageCacheComputesOncePerFrameAndKey() {
    const PluginInfo info = plugin();
    StageCache cache(info);
    ParameterValues v = info.schema.defaults();
    QVERIFY(cache.keyOf({"three"}, v).empty());  // no declared keys: no reuse
    const std::string k1 = cache.keyOf({"one"}, v);
    v.set("i", int64_t(7));
    QCOMPARE(cache.keyOf({"one"}, v), k1);  // "one" does not read i
    QVERIFY(cache.keyOf({"one", "two"}, v) != cache.keyOf({"one", "two"}, info.schema.defaults()));

    std::atomic<int> computed{0};
    const auto run = [&](int64_t slot) {
      RunContext ctx;
      ctx.setStageCache(&cache, slot);
      auto value = cache.reuse<int>(ctx, k1, std::function<int()>([&] {
                                      ctx.record("one", 1000);
                                      ++computed;
                                      return static_cast<int>(slot) * 10;
                                    }));
      return std::make_pair(*value, ctx.timings());
    };
    std::vector<std::thread> threads;
    std::atomic<int> wrong{0};
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&] {
        for (int64_t slot = 0; slot < 5; ++slot) {
          const auto [value, timings] = run(slot);
          if (value != slot * 10 || timings.size() != 1 || timings[0].ns != 1000) ++wrong;
        }
      });
    for (std::thread& t : threads) t.join();
    QCOMPARE(wrong.load(), 0);
    QCOMPARE(computed.load(), 5);
    QCOMPARE(cache.misses(), int64_t(5));
    QCOMPARE(cache.hits(), int64_t(15));

    // A failed computation is not cached.
    RunContext ctx;
    ctx.setStageCache(&cache, 9);
    QVERIFY(test::errorOf([&] {
              cache.reuse<int>(ctx, k1, std::function<int()>([]() -> int { throw Error("boom"); }));
            }) == "boom");
    QCOMPARE(*cache.reuse<int>(ctx, k1, std::function<int()>([] { return 1; })), 1);
  }
};

QTEST_GUILESS_MAIN(TestSweepSpec)
#include "test_sweep_spec.moc"
