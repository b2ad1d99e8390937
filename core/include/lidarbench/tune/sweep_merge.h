#pragma once
// Combines the part directories of a sharded sweep (`sweep … --shard I/N`) into the output of the
// unsharded sweep: results.json equal byte for byte except timing-dependent fields.
#include <string>
#include <vector>

namespace lb::tune {

// Throws lb::Error naming the directory for a missing or unreadable part, parts of different sweeps,
// a shard given twice or missing.
void mergeSweepParts(const std::vector<std::string>& partDirs, const std::string& outDir);

}  // namespace lb::tune
