#pragma once
// Shared by the sweep's runner, output writer and merge (not public).
#include <string>
#include <vector>

#include "lidarbench/tune/sweep.h"

namespace lb::tune {

// A finished row as a small text record (the work area's files and a shard's rows.txt); doubles are
// written so they read back exactly.
std::string rowToText(const SweepRow& row);
SweepRow rowFromText(const std::string& text, const std::string& origin, size_t variedCount);

// The sweep as canonical text: base parameters resolved (no preset path), without --jobs and --shard.
// Equal texts mean the same sweep (resume, merge).
std::string specToText(const SweepSpec& spec, const ParameterValues& base, const PluginInfo& info);
// Reads specToText back (presetPath empty, assignments = every base parameter).
SweepSpec specFromText(const std::string& text, const std::string& origin, const PluginInfo& info,
                       const ClassTable& classes);

// Objective, eligibility, best and Pareto set of the rows (sorted by combination).
void finishOutcome(SweepOutcome& outcome, const SweepSpec& spec, const Objective& objective,
                   const ParameterValues& base);

struct OutputInput {
  const SweepSpec& spec;  // shard set for a part
  const PluginInfo& info;
  const ParameterValues& base;
  const Objective& objective;
  const ClassTable& classes;
  std::string specText;  // specToText
};
void writeOutputDir(const OutputInput& in, const SweepOutcome& outcome, const std::string& outDir);

ParameterValues withVaried(const ParameterValues& base, const SweepSpec& spec,
                           const std::vector<ParameterValue>& values);

}  // namespace lb::tune
