#pragma once
// Outputs of simulate and convert that are one recording file rather than a dataset root: HDF5.
#include <QCommandLineParser>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lidarbench/dataset.h"
#include "lidarbench/frame_source.h"
#include "lidarbench/sim/sim_source.h"

namespace lb::cli {

// simulate --format hdf5: `frames` simulated frames with their truth and poses into the file `out`.
void simulateToHdf5(const sim::Simulator& simulator, const sim::SimSpec& spec, const std::string& sceneText,
                    int64_t frames, const std::string& out, std::vector<sim::FrameSummary>& summaries);
// convert IN OUT --format hdf5: the frames of `source` (as --frames/--seconds allow) with their truth,
// the class table, the sensor and the poses the input has. Returns {frames, points}.
std::pair<int64_t, int64_t> convertToHdf5(FrameSource& source, const std::string& in, const std::string& out,
                                          const QCommandLineParser& parser);
// The pose an HDF5 source stores with frame `index` (convert HDF5 → dataset writes them to poses.csv);
// nullopt for other sources.
std::optional<Pose> storedPose(FrameSource& source, int64_t index);

}  // namespace lb::cli
