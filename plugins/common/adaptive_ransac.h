#pragma once
// Plane RANSAC with adaptive stopping, for clouds of any size: hypotheses from three distinct points
// (collinear samples rejected and counted, never fitted), scored on a fixed random subset of the points,
// stopping once the stated confidence of having drawn an all-inlier sample is reached (or at the
// iteration cap); then one pass over all points, least-squares refits while the support grows, and the
// final inliers. Its own seeded generator: two instances on two threads never share state.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "geometry.h"

namespace lb::plugin {

struct AdaptiveRansacOptions {
  double threshold = 0.05;       // metres
  int maxIterations = 1000;      // hypotheses at most (degenerate draws included)
  double confidence = 0.99;      // of having drawn one all-inlier sample
  size_t scoringPoints = 20000;  // hypotheses are scored on this many points (0 = all)
  uint64_t seed = 1;
  // Optional constraint: the normal within maxAxisAngleDeg of `axis` (unit); none when axis is zero.
  double axis[3] = {0, 0, 0};
  double maxAxisAngleDeg = 90;
};

struct AdaptiveRansacResult {
  Plane plane;
  std::vector<uint32_t> inliers;  // frame indices, ascending
  int iterations = 0;             // hypotheses drawn
  int degenerate = 0;             // of those, collinear or coincident samples
  int rejectedByAxis = 0;         // of those, planes outside the axis constraint
};

// RANSAC over the frame points at `candidates`; nullopt when no valid model was found.
std::optional<AdaptiveRansacResult> adaptiveRansacPlane(const Frame& frame,
                                                        std::span<const uint32_t> candidates,
                                                        const AdaptiveRansacOptions& options);

}  // namespace lb::plugin
