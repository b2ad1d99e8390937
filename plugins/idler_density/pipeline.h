#pragma once
// The variant-specific part of idler.density: CA, DS and SCt. Both variants fill the same FrontEnd and
// time the stages "ca", "ds", "sct" on the RunContext; SCs and PE are shared (idler_density_plugin.cpp).
#include <string>
#include <vector>

#include "density_histograms.h"
#include "idler_types.h"
#include "lidarbench/plugin/run_context.h"

namespace lb::idler {

struct FrontEnd {
  CaOutput ca;
  DensityHistograms histograms;
  AlignedPoints candidates;       // DS output: H_XY peak points minus H_YZ elongated points
  std::vector<Cluster> clusters;  // SCt output: positions into `candidates`
  int ransacIterations = 0;       // hypotheses the ground RANSAC drew (fast variant; 0 when unknown)
  // Set when CA found no ground: the later stages did not run.
  std::string failure;
};

// The output of CA, which a sweep may reuse between combinations that leave CA's keys unchanged.
struct CaStage {
  CaOutput ca;
  int ransacIterations = 0;
  std::string failure;  // no ground: the later stages do not run
};

// Histogram extent for a crop radius and the sensor height above the ground.
double histogramExtent(const Params& params, double sensorHeight);

// CA of each variant, timed as "ca" on the RunContext.
CaStage runFastCa(const Frame& frame, const Params& params, RunContext& ctx);
// PCL as the paper used it (faithful_pipeline.cpp, the plugin's only PCL translation unit).
CaStage runFaithfulCa(const Frame& frame, const Params& params, RunContext& ctx);
// DS and SCt on out.ca, timed as "ds" and "sct".
void runFastRest(const Params& params, RunContext& ctx, FrontEnd& out);
void runFaithfulRest(const Params& params, RunContext& ctx, FrontEnd& out);

}  // namespace lb::idler
