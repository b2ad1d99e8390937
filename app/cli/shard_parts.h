#pragma once
// Sharded work (--shard I/N on eval and run) and the part directories `merge` combines:
// every part holds part.json (what command it is a part of) and part_state.json (what an exact merge
// needs that the part's own report does not keep: per-frame evaluations or point counts, and the timing
// statistics' full state).
#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli_util.h"
#include "lidarbench/eval/timing_stats.h"
#include "lidarbench/plugin/runner.h"

namespace lb::cli {

struct Shard {
  int64_t index = 0, count = 1;
};

// "I/N" with 0 <= I < N; UsageError naming --shard otherwise.
Shard parseShard(const std::string& text);
// Frames [first, end) of shard I of N over `total` frames: contiguous blocks whose sizes differ by at
// most one (neighbouring scans stay together, and the parts in shard order are the frames in order).
std::pair<int64_t, int64_t> shardRange(int64_t total, const Shard& shard);
void addShardOption(QCommandLineParser& parser);
std::optional<Shard> shardOption(const QCommandLineParser& parser);

// --shard on a command: which frames this part processes. planShard restricts `loop` to them.
struct ShardPlan {
  Shard shard;
  int64_t total = 0;                  // frames of the unsharded command
  std::pair<int64_t, int64_t> range;  // [first, end) of this part
};
std::optional<ShardPlan> planShard(const QCommandLineParser& parser, const FrameSource& source,
                                   FrameLoopOptions& loop);

// part.json of a sharded command: {kind, shard: [I, N], algorithm, version, parameters, source,
// frames: {first, end, total}, options: {name: [values]}, preset} — options are the command's options
// except the per-part ones (--shard, --out, report files), preset is the parameters as preset YAML.
QJsonObject partHeader(const std::string& kind, const ShardPlan& plan, const AlgorithmSetup& setup,
                       const std::string& source, const QCommandLineParser& parser);

struct PartDir {
  std::string path;
  QJsonObject header;  // part.json
  Shard shard;
};
// Reads part.json of every directory and checks that they are the N parts of one command, each once;
// returns them in shard order. Throws lb::Error with one clear message otherwise. For kinds this build
// merges itself (eval, run) every field but the shard and frame range must agree.
std::vector<PartDir> loadParts(const std::vector<std::string>& dirs);

// JSON files of the parts (numbers are written shortest-exact and read back bit for bit).
QJsonObject readJsonObject(const std::string& path);
std::string jsonText(const QJsonObject& object);

// The complete state of timing statistics: {stages: [{id, n, mean, m2, min, max}], total: {…}} (point
// counts are not part of it; parts store them per frame so a merge can replay them in frame order).
QJsonObject timingState(const TimingStats& stats);
TimingStats timingFromState(const QJsonObject& state, const std::vector<StageInfo>& stages,
                            const std::string& origin);
// [[stage, points], …] of one frame's result.
QJsonArray stagePointsJson(const std::vector<StageOutput>& stages);
std::vector<StageOutput> stagePointsFrom(const QJsonValue& value, const std::string& origin);

// The plugin and parameters of a part, from this installation's plugins and the part's preset.
AlgorithmSetup setupOfPart(const PartDir& part);

// eval --shard: the part directory (eval.json of the part, classes.yaml, part.json, part_state.json).
struct EvalPartInput {
  const class Evaluator& evaluator;
  const AlgorithmSetup& setup;
  const class ClassTable& classes;
  std::string source;
  QJsonObject header;
  std::map<int64_t, std::vector<StageOutput>> stagePoints;  // by frame index: point counts after each stage
};
void writeEvalPart(const std::string& outDir, const EvalPartInput& in);
void mergeEvalParts(const std::vector<PartDir>& parts, const std::string& outDir);

// run --shard: part.json and part_state.json beside the run's usual output.
QJsonObject runPartState(const TimingStats& stats,
                         const std::map<int64_t, std::vector<StageOutput>>& stagePoints);
void mergeRunParts(const std::vector<PartDir>& parts, const std::string& outDir);

}  // namespace lb::cli
