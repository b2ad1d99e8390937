#pragma once
// eval --plots DIR: the three evaluation plots as PNGs, rendered offscreen (no display) through the same
// charts as the GUI's Plots dock (render/eval_plots.h).
#include <string>
#include <vector>

namespace lb {
class Evaluator;
}

namespace lb::cli {

// Writes DIR/plot_*.png atomically (the directory appears when complete); returns the file names.
// Throws lb::Error naming DIR on failure, or when the build has no offscreen renderer.
std::vector<std::string> writeEvalPlots(const std::string& dir, const Evaluator& evaluator);

}  // namespace lb::cli
