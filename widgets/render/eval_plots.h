#pragma once
// The three evaluation plots filled from a session's evaluation: stage-time box plots, TP / FN / FP per
// frame and the object map. One code path for the GUI's Plots dock and `lidarbench-cli eval --plots`,
// which renders the same charts offscreen. No Qt Widgets, no VTK in this header.
#include <string>
#include <vector>

#include "render/charts.h"

namespace lb {
class Evaluator;
struct PluginInfo;
}  // namespace lb

namespace lb::render {

struct EvalCharts {
  Chart* stageTimes = nullptr;
  Chart* frameCounts = nullptr;
  Chart* objectMap = nullptr;
};

// Fills the charts from `session` (null = empty plots); `plugin` labels the stages. Null charts are skipped.
void fillEvalCharts(const Evaluator* session, const PluginInfo* plugin, const EvalCharts& charts);

// File names of the plots in a report directory, in the order stage times, counts, object map.
const std::vector<std::string>& evalPlotFileNames();

}  // namespace lb::render
