#pragma once
// Parameter sweeps (threshold tuning): one plugin, one or more sources, a base parameter set and some
// varied parameters; every combination is run on the same frames and scored with the Evaluator, like
// `lidarbench-cli eval`. Used by `lidarbench-cli sweep` and the GUI's Tune dock. No GUI code here.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lidarbench/class_table.h"
#include "lidarbench/eval/object_matcher.h"
#include "lidarbench/eval/point_metrics.h"
#include "lidarbench/eval/roi.h"
#include "lidarbench/frame.h"
#include "lidarbench/frame_source.h"
#include "lidarbench/labels.h"
#include "lidarbench/plugin/algorithm.h"

namespace lb::tune {

// One --vary KEY=V1,V2,… (list) or KEY=LO:HI:STEP (inclusive range), checked against the schema.
struct VariedParameter {
  std::string key;
  std::vector<ParameterValue> values;  // in the order given (ranges: ascending)
  bool range = false;                  // given as LO:HI:STEP
  double lo = 0, hi = 0, step = 0;     // range form (refine halves `step`)
  std::string text;                    // as given
};
// Throws UsageError "--vary 'TEXT': …" for an unknown key, a wrong type, a value out of the schema's
// range, bad range syntax, a zero or negative step, an empty list or a key given twice (`earlier`).
VariedParameter parseVary(const std::string& text, const ParameterSchema& schema,
                          const std::vector<VariedParameter>& earlier = {});

struct SearchMode {
  enum class Kind { Grid, Random, Refine };
  Kind kind = Kind::Grid;
  int64_t samples = 0;       // Random: how many combinations
  uint64_t seed = 1;         // Random: sampler seed
  std::string text() const;  // "grid", "random:N:SEED", "refine"
};
// "grid", "random:N" or "random:N:SEED", "refine"; throws UsageError naming --search.
SearchMode parseSearchMode(const std::string& text);

struct Objective {
  enum class Metric { PointsF1, PointsIou, ObjectsAccuracy, ObjectsF1 };
  Metric metric = Metric::PointsF1;
  uint16_t classId = 0;
  std::string className;
  std::string text() const;  // "points.f1:ground"
};
// points.f1:CLASS, points.iou:CLASS, objects.accuracy:CLASS (TP / (TP + FN + FP)), objects.f1:CLASS.
Objective parseObjective(const std::string& text, const ClassTable& classes);

// What a sweep is. Sources are SOURCE strings as for eval (files, dataset roots, sim: specs).
struct SweepSpec {
  std::string pluginId;
  std::vector<std::string> sources;
  std::string presetPath;                // base preset ("" = the plugin's defaults)
  std::vector<std::string> assignments;  // --set key=value on top of the preset
  std::vector<VariedParameter> varied;
  SearchMode search;
  std::optional<Objective> objective;  // nullopt: points.f1 of the plugin's category class
  std::optional<double> maxMs;         // mean total ms above this: not eligible
  std::optional<int64_t> frames;       // per source (required for unbounded sources)
  std::vector<std::string> roi;        // --roi specs (intersection)
  ChannelSegment channelSegment;
  double matchRadius = kDefaultMatchRadius;
  std::vector<std::string> validationSources;  // --validate
  std::optional<double> split;                 // --split F: first F of each source's frames train
  int validateTop = 5;                         // K best combinations scored on the validation frames
  std::optional<std::pair<int, int>> shard;    // {I, N}: the I-th of N parts of the combinations
  int jobs = 0;                                // worker threads (0 = all cores)
  bool stageReuse = true;                      // give plugins a per-sweep StageCache
  SourceOptions sourceOptions;
};

// Per-stage timing of one combination over its frames, milliseconds.
struct TimingSummary {
  std::string id;  // stage id, or "total"
  double meanMs = 0, minMs = 0, maxMs = 0, stdMs = 0;
};

struct Scores {
  int64_t frames = 0;
  std::map<uint16_t, ClassCounts> points;    // per class id, point level
  std::map<uint16_t, ObjectCounts> objects;  // per class id, object level
  std::optional<double> objective;           // nullopt when undefined (zero denominator)
};

// One evaluated combination.
struct SweepRow {
  int64_t combination = 0;             // index in the sweep's combination list
  std::vector<ParameterValue> values;  // one per SweepSpec::varied, same order
  Scores train;
  std::vector<TimingSummary> stages;  // plugin stages in metadata order, then extra ids
  TimingSummary total;                // id "total"
  bool eligible = true;               // objective defined and within --max-ms
  std::optional<Scores> validation;   // for the K best, when validating
};

struct SweepProgress {
  int64_t done = 0, total = 0;    // combinations finished / in the sweep (or shard) so far
  const SweepRow* row = nullptr;  // the combination just finished (valid during the callback only)
  bool resumed = false;           // the row was read back from the work area, not run
};
// Called from worker threads, one call at a time.
using ProgressCallback = std::function<void(const SweepProgress&)>;

// Frames decoded or simulated once and shared read-only by every combination.
struct SweepFrame {
  Frame frame;
  FrameLabels truth;
  size_t group = 0;  // index into SweepFrames::groups (one per source)
};
struct SweepFrameGroup {
  std::string source;
  std::optional<SensorSetup> sensor;  // with elevations, for channels>=N and the plugins
  RegionOfInterest roi;
};
struct SweepFrames {
  std::vector<SweepFrame> frames;
  std::vector<SweepFrameGroup> groups;
  ClassTable classes = ClassTable::builtin();
};
// Reads --frames N (or all) frames of each source with their truth; throws Error for a frame without
// labels. `roi` specs are resolved per source (its sensor).
SweepFrames loadSweepFrames(const std::vector<std::string>& sources, const SweepSpec& spec);

struct SweepOutcome {
  std::vector<SweepRow> rows;      // by combination index
  int64_t combinations = 0;        // in the whole sweep (all shards)
  std::optional<size_t> best;      // index into rows
  std::vector<size_t> pareto;      // indices into rows, by mean total ms
  ParameterValues bestParameters;  // complete, when best is set
  bool validated = false;
  int64_t resumed = 0;  // rows read back from the work area
  int64_t stageCacheHits = 0, stageCacheMisses = 0;
};

class SweepRunner {
 public:
  // Resolves the plugin and the base parameters, checks every varied value, the objective, the search
  // and the shard (UsageError before anything runs).
  explicit SweepRunner(SweepSpec spec);
  ~SweepRunner();
  SweepRunner(const SweepRunner&) = delete;
  SweepRunner& operator=(const SweepRunner&) = delete;

  const SweepSpec& spec() const;
  const PluginInfo& plugin() const;
  const ParameterValues& baseParameters() const;
  const Objective& objective() const;
  // Combinations known before running (grid or random samples; refine adds more as it goes).
  int64_t plannedCombinations() const;
  // The spec as canonical text (without --jobs): a resumed or merged sweep must have the same.
  std::string fingerprint() const;
  // The training frames (loaded by loadFrames/setFrames or run); throws lb::Error before.
  const SweepFrames& frames() const;

  // Loads the frames (train and validation) from the spec's sources. Optional: run() loads them itself.
  void setFrames(SweepFrames train, std::optional<SweepFrames> validation = std::nullopt);
  void loadFrames();

  // Runs every combination (of this shard). `workDir` non-empty: finished rows are recorded there
  // atomically and rows already there are read back instead of run (resume). Throws Cancelled when
  // `cancel` becomes true (finished rows stay in workDir).
  SweepOutcome run(const ProgressCallback& progress = {}, const std::atomic<bool>* cancel = nullptr,
                   const std::string& workDir = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

// Writes the output directory atomically (appears only complete): results.csv, results.json, best.yaml,
// pareto.csv, part.json (shards) and plots/ (when a plot renderer is registered).
void writeSweepOutput(const SweepRunner& runner, const SweepOutcome& outcome, const std::string& outDir);

// The default work area of an output directory (a hidden sibling), where a sweep records finished rows.
std::string sweepWorkDir(const std::string& outDir);

}  // namespace lb::tune

namespace lb::tune {

// Plots of a sweep's output (plots/): core draws none itself; an executable that links the offscreen
// renderer registers one (lidarbench-cli does). Without one, writeSweepOutput skips plots.
struct SweepPlotInput {
  const SweepSpec& spec;
  const SweepOutcome& outcome;
  const ClassTable& classes;
  const Objective& objective;
};
// Writes PNG files into plotsDir (which exists); returns their file names.
using SweepPlotter =
    std::function<std::vector<std::string>(const SweepPlotInput&, const std::string& plotsDir)>;
void setSweepPlotter(SweepPlotter plotter);
bool hasSweepPlotter();

// The objective of a set of scores.
std::optional<double> objectiveValue(const Objective& objective, const Scores& scores);

}  // namespace lb::tune
