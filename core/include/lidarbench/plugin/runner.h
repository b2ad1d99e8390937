#pragma once
// Resolving an algorithm with its parameters, and running it on a frame with timing and result checks.
// Shared by the CLI, the GUI worker and the tests so they behave the same.
#include <memory>
#include <string>
#include <vector>

#include "lidarbench/plugin/algorithm.h"
#include "lidarbench/plugin/plugin_registry.h"

namespace lb {

struct AlgorithmSetup {
  PluginInfo info;
  ParameterValues parameters;  // complete and validated
  std::unique_ptr<Algorithm> algorithm;
};

// ALGO, then the preset file (if any), then the --set assignments on top. Throws UsageError for an
// unknown id, key or out-of-range value; Error for an unreadable preset.
AlgorithmSetup prepareAlgorithm(const PluginRegistry& registry, const std::string& id,
                                const std::string& presetPath, const std::vector<std::string>& assignments);

// Runs the algorithm: fills result.timing from the context plus a last row kOtherStageId ("other") for the
// rest of the call's wall time, so totalNs() is the whole call (never less than the sum of the named
// stages); checks pointClass has one entry per point
// and turns a plugin exception (other than Cancelled) into lb::Error naming the plugin and frame.
Result runAlgorithm(Algorithm& algorithm, const PluginInfo& info, const Frame& frame,
                    const ParameterValues& params, RunContext& ctx);

// `run`'s output (the CLI's run and the GUI's batch run write the same dataset):
// refuses an output root that holds frames/ (a source dataset), so predictions never go over its labels;
void refuseSourceDatasetAsOutput(const std::string& outDir);
// the class table predictions are written with: the source dataset's own, else the built-in one;
class ClassTable predictionClasses(const class FrameSource& source);
// one frame: runs the algorithm, adds its timings to `stats`, writes its predictions as labels and
// returns the result.
Result runAndWritePredictions(const AlgorithmSetup& setup, const Frame& frame, RunContext& ctx,
                              class TimingStats& stats, class DatasetWriter& writer);

// {key: value, …} in schema order, for summary.json / eval --json.
void writeParametersJson(class JsonWriter& w, const PluginInfo& info, const ParameterValues& values);

}  // namespace lb
