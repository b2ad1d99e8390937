#pragma once
// What `lidarbench-cli eval` and a sweep share around the Evaluator: the sensor a source is scored with,
// the truth of each frame, and one frame run through the plugin and scored.
#include <optional>
#include <string>

#include "lidarbench/class_table.h"
#include "lidarbench/eval/evaluator.h"
#include "lidarbench/frame_source.h"
#include "lidarbench/plugin/runner.h"

namespace lb {

// The sensor for the channels>=N region and the plugins: the source's own, `sensorName` (a sensor model)
// and `pose` overriding it; with laser elevations filled in.
std::optional<SensorSetup> resolveEvalSensor(const FrameSource& source,
                                             const std::optional<std::string>& sensorName,
                                             const std::optional<Pose>& pose);

// The class table labels are read with: the labels root's, else the dataset's, else the built-in one.
ClassTable evalClasses(const FrameSource& source, const std::string& labelsDir);

// The truth of a frame: the labels of `labelsDir` (a labeled dataset root) when given, else the source's
// own. Throws lb::Error naming the source and frame when there is none.
FrameLabels evalTruth(FrameSource& source, const Frame& frame, const std::string& labelsDir,
                      const ClassTable& classes);

// Runs the algorithm on one frame (runAlgorithm) and scores it.
const FrameEvaluation& runAndEvaluate(Algorithm& algorithm, const PluginInfo& info,
                                      const ParameterValues& params, const Frame& frame,
                                      const FrameLabels& truth, RunContext& ctx, Evaluator& evaluator);

}  // namespace lb
