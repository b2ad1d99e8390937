#include "lidarbench/plugin/runner.h"

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "lidarbench/class_table.h"
#include "lidarbench/dataset.h"
#include "lidarbench/error.h"
#include "lidarbench/eval/timing_stats.h"
#include "lidarbench/frame_source.h"
#include "lidarbench/plugin/capabilities.h"
#include "lidarbench/plugin/preset.h"
#include "lidarbench/util/json_writer.h"

namespace lb {

void writeParameterValue(JsonWriter& w, const ParameterValue& v);

namespace {
QString q(const std::string& s) {
  return QString::fromStdString(s);
}
}  // namespace

AlgorithmSetup prepareAlgorithm(const PluginRegistry& registry, const std::string& id,
                                const std::string& presetPath, const std::vector<std::string>& assignments) {
  AlgorithmSetup setup;
  setup.info = registry.get(id);
  ParameterValues values = setup.info.schema.defaults();
  if (!presetPath.empty()) {
    const Preset preset = loadPreset(presetPath, setup.info);
    for (const auto& [k, v] : preset.parameters.all()) values.set(k, v);
  }
  setup.parameters = setup.info.schema.applyAssignments(values, assignments);
  setup.algorithm = registry.create(id);
  return setup;
}

Result runAlgorithm(Algorithm& algorithm, const PluginInfo& info, const Frame& frame,
                    const ParameterValues& params, RunContext& ctx) {
  ctx.clearTimings();
  const std::optional<Frame> provided = provideCapabilities(info, frame, ctx);
  Result r;
  const auto start = std::chrono::steady_clock::now();
  try {
    r = algorithm.run(provided ? *provided : frame, params, ctx);
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(QCoreApplication::translate("lb::Runner", "%1: algorithm '%2' failed on frame %3: %4")
                    .arg(q(frame.sourceName), q(info.id))
                    .arg(frame.index)
                    .arg(QString::fromUtf8(e.what()))
                    .toStdString());
  }
  const int64_t wallNs =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count();
  r.timing = ctx.timings();
  // The whole call is the total: what the named stages do not cover (setup, copies, the result's
  // allocation) is its own row, so the stage rows add up to the call's wall time.
  int64_t staged = 0;
  for (const StageTiming& t : r.timing) staged += t.ns;
  r.timing.push_back({kOtherStageId, std::max<int64_t>(0, wallNs - staged)});
  if (r.pointClass && r.pointClass->size() != frame.size()) {
    throw Error(QCoreApplication::translate(
                    "lb::Runner", "algorithm '%1' returned %2 point classes for a frame of %3 points")
                    .arg(q(info.id))
                    .arg(r.pointClass->size())
                    .arg(frame.size())
                    .toStdString());
  }
  return r;
}

void writeParametersJson(JsonWriter& w, const PluginInfo& info, const ParameterValues& values) {
  w.beginObject();
  for (const ParameterSpec& s : info.schema.specs()) {
    if (!values.contains(s.key)) continue;
    w.key(s.key);
    writeParameterValue(w, values.get(s.key));
  }
  w.endObject();
}

void refuseSourceDatasetAsOutput(const std::string& outDir) {
  if (std::filesystem::exists(std::filesystem::path(outDir) / "frames"))
    throw Error(QCoreApplication::translate(
                    "lb::Runner",
                    "%1: holds frames/ (a source dataset); refusing to write predictions over its labels")
                    .arg(QString::fromStdString(outDir))
                    .toStdString());
}

ClassTable predictionClasses(const FrameSource& source) {
  if (const auto* ds = dynamic_cast<const DatasetSource*>(&source)) return ds->classes();
  return ClassTable::builtin();
}

Result runAndWritePredictions(const AlgorithmSetup& setup, const Frame& frame, RunContext& ctx,
                              TimingStats& stats, DatasetWriter& writer) {
  Result r = runAlgorithm(*setup.algorithm, setup.info, frame, setup.parameters, ctx);
  stats.add(r);
  FrameLabels labels;
  if (r.pointClass) labels.points = r.packedLabels(frame.size());
  labels.objects = r.objects;
  writer.writeLabels(frame.index, frame, labels);
  return r;
}

}  // namespace lb
