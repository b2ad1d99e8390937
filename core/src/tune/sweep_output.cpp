// The sweep's output directory: results.csv/json, best.yaml, pareto.csv, plots/ and, for a shard,
// part.json with the records merge reads back.
#include <QCoreApplication>
#include <algorithm>
#include <filesystem>
#include <mutex>
#include <set>

#include "lidarbench/atomic_file.h"
#include "lidarbench/error.h"
#include "lidarbench/plugin/preset.h"
#include "lidarbench/plugin/runner.h"
#include "lidarbench/util/json_writer.h"
#include "lidarbench/util/text.h"
#include "sweep_internal.h"

namespace fs = std::filesystem;

namespace lb {
void writeParameterValue(JsonWriter& w, const ParameterValue& v);
}

namespace lb::tune {
namespace {

std::mutex plotterMutex;
SweepPlotter& plotterSlot() {
  static SweepPlotter plotter;
  return plotter;
}

std::optional<double> accuracyOf(const ObjectCounts& k) {
  return k.total() ? std::optional<double>(double(k.tp) / double(k.total())) : std::nullopt;
}
std::optional<double> objectF1(const ObjectCounts& k) {
  const int64_t den = 2 * k.tp + k.fp + k.fn;
  return den ? std::optional<double>(2.0 * double(k.tp) / double(den)) : std::nullopt;
}

std::string cell(const std::optional<double>& v) {
  return v ? formatDouble(*v) : std::string();
}

std::string csvQuote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

struct Columns {
  std::vector<uint16_t> pointClasses, objectClasses;
  std::vector<std::string> stages;
};

Columns columnsOf(const SweepOutcome& outcome, const PluginInfo& info) {
  Columns c;
  std::set<uint16_t> p, o;
  for (const SweepRow& r : outcome.rows) {
    for (const auto& [id, k] : r.train.points) p.insert(id);
    for (const auto& [id, k] : r.train.objects) o.insert(id);
  }
  c.pointClasses.assign(p.begin(), p.end());
  c.objectClasses.assign(o.begin(), o.end());
  for (const StageInfo& s : info.stages) c.stages.push_back(s.id);
  for (const SweepRow& r : outcome.rows)
    for (const TimingSummary& t : r.stages)
      if (std::find(c.stages.begin(), c.stages.end(), t.id) == c.stages.end()) c.stages.push_back(t.id);
  return c;
}

void writeScoresJson(JsonWriter& w, const Scores& s, const ClassTable& classes) {
  w.field("frames", s.frames).field("objective", s.objective);
  w.key("points").beginObject().key("per_class").beginObject();
  for (const auto& [id, k] : s.points) {
    w.key(classes.nameOf(id)).beginObject();
    w.field("tp", k.tp).field("fp", k.fp).field("fn", k.fn);
    w.field("precision", k.precision()).field("recall", k.recall()).field("f1", k.f1()).field("iou", k.iou());
    w.endObject();
  }
  w.endObject().endObject();
  w.key("objects").beginObject().key("per_class").beginObject();
  for (const auto& [id, k] : s.objects) {
    w.key(classes.nameOf(id)).beginObject();
    w.field("tp", k.tp).field("fp", k.fp).field("fn", k.fn);
    w.field("tp_pct", k.tpPct()).field("fn_pct", k.fnPct()).field("fp_pct", k.fpPct());
    w.field("accuracy", accuracyOf(k)).field("f1", objectF1(k));
    w.endObject();
  }
  w.endObject().endObject();
}

void writeTiming(JsonWriter& w, const TimingSummary& t) {
  w.field("mean_ms", t.meanMs).field("min_ms", t.minMs).field("max_ms", t.maxMs).field("std_ms", t.stdMs);
}

void writeVaried(JsonWriter& w, const SweepSpec& spec, const std::vector<ParameterValue>& values) {
  w.beginObject();
  for (size_t k = 0; k < spec.varied.size(); ++k) {
    w.key(spec.varied[k].key);
    writeParameterValue(w, values[k]);
  }
  w.endObject();
}

std::string resultsJson(const OutputInput& in, const SweepOutcome& outcome) {
  const SweepSpec& spec = in.spec;
  JsonWriter w;
  w.beginObject().field("kind", "sweep").field("algorithm", in.info.id).field("version", in.info.version);
  w.key("sources").beginArray();
  for (const std::string& s : spec.sources) w.value(s);
  w.endArray();
  w.key("parameters");
  writeParametersJson(w, in.info, in.base);
  w.key("varied").beginArray();
  for (const VariedParameter& v : spec.varied) {
    w.beginObject().field("key", v.key).key("values").beginArray();
    for (const ParameterValue& x : v.values) writeParameterValue(w, x);
    w.endArray().endObject();
  }
  w.endArray();
  w.field("search", spec.search.text()).field("objective", in.objective.text());
  w.key("max_ms");
  spec.maxMs ? w.value(*spec.maxMs) : w.null();
  w.key("frames_per_source");
  spec.frames ? w.value(*spec.frames) : w.null();
  w.key("roi").beginArray();
  for (const std::string& r : spec.roi) w.value(r);
  w.endArray();
  w.field("match_radius", spec.matchRadius);
  w.key("validation");
  if (spec.validationSources.empty() && !spec.split) {
    w.null();
  } else {
    w.beginObject().key("sources").beginArray();
    for (const std::string& s : spec.validationSources) w.value(s);
    w.endArray().key("split");
    spec.split ? w.value(*spec.split) : w.null();
    w.field("top", spec.validateTop).endObject();
  }
  w.field("combinations", outcome.combinations);
  w.key("best");
  if (outcome.best) {
    const SweepRow& b = outcome.rows[*outcome.best];
    w.beginObject().field("combination", b.combination).key("parameters");
    writeVaried(w, spec, b.values);
    w.field("objective", b.train.objective).endObject();
  } else {
    w.null();
  }
  w.key("rows").beginArray();
  for (const SweepRow& r : outcome.rows) {
    w.beginObject().field("combination", r.combination).key("parameters");
    writeVaried(w, spec, r.values);
    w.field("eligible", r.eligible);
    writeScoresJson(w, r.train, in.classes);
    w.key("timing").beginObject().key("stages").beginArray();
    for (const TimingSummary& t : r.stages) {
      w.beginObject().field("id", t.id);
      writeTiming(w, t);
      w.endObject();
    }
    w.endArray().key("total").beginObject();
    writeTiming(w, r.total);
    w.endObject().endObject();
    w.key("validation");
    if (r.validation) {
      w.beginObject();
      writeScoresJson(w, *r.validation, in.classes);
      w.endObject();
    } else {
      w.null();
    }
    w.endObject();
  }
  w.endArray().endObject();
  return w.str() + "\n";
}

std::string resultsCsv(const OutputInput& in, const SweepOutcome& outcome) {
  const Columns c = columnsOf(outcome, in.info);
  std::vector<std::string> head{"combination"};
  for (const VariedParameter& v : in.spec.varied) head.push_back(v.key);
  for (const char* h : {"objective", "eligible", "frames"}) head.push_back(h);
  for (uint16_t id : c.pointClasses)
    for (const char* m : {"tp", "fp", "fn", "precision", "recall", "f1", "iou"})
      head.push_back("points." + in.classes.nameOf(id) + "." + m);
  for (uint16_t id : c.objectClasses)
    for (const char* m : {"tp", "fn", "fp", "accuracy", "f1"})
      head.push_back("objects." + in.classes.nameOf(id) + "." + m);
  std::vector<std::string> timed = c.stages;
  timed.push_back("total");
  for (const std::string& s : timed)
    for (const char* m : {"mean_ms", "min_ms", "max_ms", "std_ms"}) head.push_back(s + "." + m);
  if (outcome.validated)
    for (const char* h : {"validation.frames", "validation.objective"}) head.push_back(h);
  std::string out;
  for (size_t i = 0; i < head.size(); ++i) out += (i ? "," : "") + csvQuote(head[i]);
  out += "\n";
  for (const SweepRow& r : outcome.rows) {
    std::vector<std::string> f{std::to_string(r.combination)};
    for (const ParameterValue& v : r.values) f.push_back(valueToString(v));
    f.push_back(cell(r.train.objective));
    f.push_back(r.eligible ? "1" : "0");
    f.push_back(std::to_string(r.train.frames));
    for (uint16_t id : c.pointClasses) {
      const auto it = r.train.points.find(id);
      const ClassCounts k = it == r.train.points.end() ? ClassCounts{} : it->second;
      for (int64_t n : {k.tp, k.fp, k.fn}) f.push_back(std::to_string(n));
      for (const auto& v : {k.precision(), k.recall(), k.f1(), k.iou()}) f.push_back(cell(v));
    }
    for (uint16_t id : c.objectClasses) {
      const auto it = r.train.objects.find(id);
      const ObjectCounts k = it == r.train.objects.end() ? ObjectCounts{} : it->second;
      for (int64_t n : {k.tp, k.fn, k.fp}) f.push_back(std::to_string(n));
      f.push_back(cell(accuracyOf(k)));
      f.push_back(cell(objectF1(k)));
    }
    for (const std::string& s : timed) {
      const TimingSummary* t = s == "total" ? &r.total : nullptr;
      for (const TimingSummary& x : r.stages)
        if (x.id == s) t = &x;
      if (t)
        for (double v : {t->meanMs, t->minMs, t->maxMs, t->stdMs}) f.push_back(formatDouble(v));
      else
        f.insert(f.end(), 4, std::string());
    }
    if (outcome.validated) {
      f.push_back(r.validation ? std::to_string(r.validation->frames) : std::string());
      f.push_back(r.validation ? cell(r.validation->objective) : std::string());
    }
    for (size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + csvQuote(f[i]);
    out += "\n";
  }
  return out;
}

std::string paretoCsv(const OutputInput& in, const SweepOutcome& outcome) {
  std::string out = "combination";
  for (const VariedParameter& v : in.spec.varied) out += "," + csvQuote(v.key);
  out += ",objective,mean_total_ms\n";
  for (size_t i : outcome.pareto) {
    const SweepRow& r = outcome.rows[i];
    out += std::to_string(r.combination);
    for (const ParameterValue& v : r.values) out += "," + csvQuote(valueToString(v));
    out += "," + cell(r.train.objective) + "," + formatDouble(r.total.meanMs) + "\n";
  }
  return out;
}

}  // namespace

void setSweepPlotter(SweepPlotter plotter) {
  std::lock_guard lock(plotterMutex);
  plotterSlot() = std::move(plotter);
}

bool hasSweepPlotter() {
  std::lock_guard lock(plotterMutex);
  return static_cast<bool>(plotterSlot());
}

void finishOutcome(SweepOutcome& outcome, const SweepSpec& spec, const Objective& objective,
                   const ParameterValues& base) {
  std::stable_sort(outcome.rows.begin(), outcome.rows.end(),
                   [](const SweepRow& a, const SweepRow& b) { return a.combination < b.combination; });
  outcome.best.reset();
  outcome.pareto.clear();
  for (size_t i = 0; i < outcome.rows.size(); ++i) {
    SweepRow& r = outcome.rows[i];
    r.train.objective = objectiveValue(objective, r.train);
    r.eligible = r.train.objective && (!spec.maxMs || r.total.meanMs <= *spec.maxMs);
    // Ties keep the earlier combination, so the best never depends on timing (without --max-ms).
    if (r.eligible && (!outcome.best || *r.train.objective > *outcome.rows[*outcome.best].train.objective))
      outcome.best = i;
  }
  for (size_t i = 0; i < outcome.rows.size(); ++i) {
    const SweepRow& r = outcome.rows[i];
    if (!r.train.objective) continue;
    bool dominated = false;
    for (const SweepRow& o : outcome.rows) {
      if (!o.train.objective || &o == &r) continue;
      const bool noWorse = *o.train.objective >= *r.train.objective && o.total.meanMs <= r.total.meanMs;
      const bool better = *o.train.objective > *r.train.objective || o.total.meanMs < r.total.meanMs;
      if (noWorse && better) {
        dominated = true;
        break;
      }
    }
    if (!dominated) outcome.pareto.push_back(i);
  }
  std::stable_sort(outcome.pareto.begin(), outcome.pareto.end(), [&](size_t a, size_t b) {
    return outcome.rows[a].total.meanMs < outcome.rows[b].total.meanMs;
  });
  if (outcome.best) outcome.bestParameters = withVaried(base, spec, outcome.rows[*outcome.best].values);
}

void writeOutputDir(const OutputInput& in, const SweepOutcome& outcome, const std::string& outDir) {
  DirectoryTransaction tx(outDir);
  const std::string dir = tx.path();
  writeFileAtomic(dir + "/results.json", resultsJson(in, outcome));
  writeFileAtomic(dir + "/results.csv", resultsCsv(in, outcome));
  writeFileAtomic(dir + "/pareto.csv", paretoCsv(in, outcome));
  if (outcome.best) {
    Preset preset{in.info.id, in.info.version, {}};
    const ParameterValues defaults = in.info.schema.defaults();
    for (const auto& [k, v] : outcome.bestParameters.all())
      if (!defaults.contains(k) || !(defaults.get(k) == v)) preset.parameters.set(k, v);
    writeFileAtomic(dir + "/best.yaml", "# best of a lidarbench-cli sweep (" + in.objective.text() + ")\n" +
                                            presetToYaml(preset, in.info));
  }
  if (in.spec.shard) {
    JsonWriter w;
    w.beginObject().field("kind", "sweep").key("shard").beginArray();
    w.value(in.spec.shard->first).value(in.spec.shard->second).endArray();
    w.field("algorithm", in.info.id).field("combinations", outcome.combinations);
    w.field("rows", static_cast<int64_t>(outcome.rows.size())).field("spec", in.specText).endObject();
    writeFileAtomic(dir + "/part.json", w.str() + "\n");
    std::string rows;
    for (const SweepRow& r : outcome.rows) rows += rowToText(r);
    writeFileAtomic(dir + "/rows.txt", rows);
    in.classes.save(dir + "/classes.yaml");
  }
  SweepPlotter plotter;
  {
    std::lock_guard lock(plotterMutex);
    plotter = plotterSlot();
  }
  if (plotter && !outcome.rows.empty()) {
    makeDirectories(dir + "/plots");
    plotter(SweepPlotInput{in.spec, outcome, in.classes, in.objective}, dir + "/plots");
  }
  tx.commit();
}

void writeSweepOutput(const SweepRunner& runner, const SweepOutcome& outcome, const std::string& outDir) {
  const OutputInput in{runner.spec(),      runner.plugin(),         runner.baseParameters(),
                       runner.objective(), runner.frames().classes, runner.fingerprint()};
  writeOutputDir(in, outcome, outDir);
}

std::string sweepWorkDir(const std::string& outDir) {
  fs::path p(outDir);
  while (!p.empty() && p.filename().empty()) p = p.parent_path();  // "out/" -> "out"
  return (p.parent_path() / ("." + p.filename().string() + ".sweep-work")).string();
}

}  // namespace lb::tune
