// The fast variant: one pass per stage over structure-of-arrays data, no kd-trees, an early-exit RANSAC.
#include <cmath>

#include "fast_ransac.h"
#include "grid_clustering.h"
#include "ground_alignment.h"
#include "pipeline.h"

namespace lb::idler {

double histogramExtent(const Params& params, double sensorHeight) {
  return params.cropDistance + std::abs(sensorHeight);
}

CaStage runFastCa(const Frame& frame, const Params& params, RunContext& ctx) {
  CaStage out;
  auto scope = ctx.stage("ca");
  out.ca.cropped = cropFinite(frame, params.cropDistance);
  if (out.ca.cropped.size() < 3) {
    out.failure = message(QT_TRANSLATE_NOOP(
        "lb::IdlerDensity", "no ground plane found (fewer than 3 points within crop_distance)"));
    return out;
  }
  std::vector<uint32_t> pool = out.ca.cropped;
  for (int attempt = 0; attempt < kGroundAttempts; ++attempt) {
    RansacStats stats;
    if (!fastGroundRansac(frame, pool, params, out.ca.plane, out.ca.ground, &stats)) {
      out.failure = message(QT_TRANSLATE_NOOP("lb::IdlerDensity", "no ground plane found"));
    } else {
      out.failure = checkGround(out.ca.plane, out.ca.ground.size(), out.ca.cropped.size(), params);
    }
    out.ransacIterations += stats.iterations;
    if (!out.failure.empty()) break;
    std::vector<uint32_t> below = pointsWellBelow(frame, pool, out.ca.plane, out.ca.cropped.size(), params);
    if (below.empty()) break;
    pool = std::move(below);  // a raised surface: the ground is under it
  }
  if (!out.failure.empty()) return out;
  refitToFixedPoint(frame, pool, params, out.ca.plane, out.ca.ground);
  alignNonGround(frame, out.ca);
  return out;
}

void runFastRest(const Params& params, RunContext& ctx, FrontEnd& out) {
  {
    auto scope = ctx.stage("ds");
    buildHistograms(out.ca.above, histogramExtent(params, out.ca.plane.d), params, out.histograms);
    const std::vector<uint32_t> kept = peakMinusElongated(out.ca.above, out.histograms);
    out.candidates = AlignedPoints();
    out.candidates.reserve(kept.size());
    for (uint32_t k : kept)
      out.candidates.push(out.ca.above.index[k], {out.ca.above.x[k], out.ca.above.y[k], out.ca.above.z[k]});
  }
  ctx.checkCancelled();
  {
    auto scope = ctx.stage("sct");
    out.clusters = gridEuclideanClusters(out.candidates, params.dTh, params.cMin, params.cMax);
  }
}

}  // namespace lb::idler
