#include "adaptive_ransac.h"

#include <algorithm>
#include <cmath>

#include "split_mix64.h"

namespace lb::plugin {
namespace {

struct Hypothesis {
  double a, b, c, d;
};

// Plane through three points; nullopt when they are (nearly) collinear or coincident.
std::optional<Hypothesis> planeThrough(const Frame& f, uint32_t i0, uint32_t i1, uint32_t i2) {
  const double ux = f.x[i1] - f.x[i0], uy = f.y[i1] - f.y[i0], uz = f.z[i1] - f.z[i0];
  const double vx = f.x[i2] - f.x[i0], vy = f.y[i2] - f.y[i0], vz = f.z[i2] - f.z[i0];
  const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const double norm = std::sqrt(nx * nx + ny * ny + nz * nz);
  const double scale = std::sqrt((ux * ux + uy * uy + uz * uz) * (vx * vx + vy * vy + vz * vz));
  if (!(norm > 1e-9 * scale) || !(norm > 1e-12)) return std::nullopt;  // sin(angle) below 1e-9
  Hypothesis h{nx / norm, ny / norm, nz / norm, 0};
  h.d = -(h.a * f.x[i0] + h.b * f.y[i0] + h.c * f.z[i0]);
  return h;
}

size_t countWithin(const Frame& f, std::span<const uint32_t> pts, const Hypothesis& h, float t) {
  const float a = static_cast<float>(h.a), b = static_cast<float>(h.b), c = static_cast<float>(h.c),
              d = static_cast<float>(h.d);
  size_t n = 0;
  for (uint32_t i : pts) n += std::abs(a * f.x[i] + b * f.y[i] + c * f.z[i] + d) <= t ? 1 : 0;
  return n;
}

std::vector<uint32_t> selectWithin(const Frame& f, std::span<const uint32_t> pts, const Plane& p, double t) {
  std::vector<uint32_t> in;
  const float a = static_cast<float>(p.a), b = static_cast<float>(p.b), c = static_cast<float>(p.c),
              d = static_cast<float>(p.d), tf = static_cast<float>(t);
  for (uint32_t i : pts)
    if (std::abs(a * f.x[i] + b * f.y[i] + c * f.z[i] + d) <= tf) in.push_back(i);
  return in;
}

// Iterations needed for `confidence` with inlier share w: log(1 − p) / log(1 − w³).
int neededIterations(double w, double confidence) {
  const double w3 = std::pow(std::clamp(w, 1e-6, 1.0), 3.0);
  if (w3 >= 1.0 - 1e-12) return 1;
  const double n = std::log(1.0 - std::clamp(confidence, 0.0, 0.999999)) / std::log(1.0 - w3);
  return static_cast<int>(std::min(1e9, std::ceil(n)));
}

}  // namespace

std::optional<AdaptiveRansacResult> adaptiveRansacPlane(const Frame& frame,
                                                        std::span<const uint32_t> candidates,
                                                        const AdaptiveRansacOptions& o) {
  const size_t n = candidates.size();
  if (n < 3) return std::nullopt;
  SplitMix64 rng(o.seed);
  // The scoring subset: a seeded random draw (with replacement), or every candidate.
  std::vector<uint32_t> subset;
  std::span<const uint32_t> scoring = candidates;
  if (o.scoringPoints > 0 && o.scoringPoints < n) {
    subset.resize(o.scoringPoints);
    for (uint32_t& s : subset) s = candidates[rng.below(n)];
    scoring = subset;
  }
  const bool constrained = o.axis[0] != 0 || o.axis[1] != 0 || o.axis[2] != 0;
  const double minAxisCos = std::cos(o.maxAxisAngleDeg * M_PI / 180.0);
  AdaptiveRansacResult r;
  std::optional<Hypothesis> best;
  size_t bestCount = 0;
  int needed = o.maxIterations;
  while (r.iterations < std::min(needed, o.maxIterations)) {
    ++r.iterations;
    const uint32_t i0 = candidates[rng.below(n)], i1 = candidates[rng.below(n)],
                   i2 = candidates[rng.below(n)];
    const auto h = (i0 == i1 || i1 == i2 || i0 == i2) ? std::nullopt : planeThrough(frame, i0, i1, i2);
    if (!h) {
      ++r.degenerate;
      continue;
    }
    if (constrained && std::abs(h->a * o.axis[0] + h->b * o.axis[1] + h->c * o.axis[2]) < minAxisCos) {
      ++r.rejectedByAxis;
      continue;
    }
    const size_t count = countWithin(frame, scoring, *h, static_cast<float>(o.threshold));
    if (count > bestCount) {
      bestCount = count;
      best = h;
      needed =
          neededIterations(static_cast<double>(count) / static_cast<double>(scoring.size()), o.confidence);
    }
  }
  if (!best) return std::nullopt;
  const auto plane = planeFromCoefficients(best->a, best->b, best->c, best->d);
  if (!plane) return std::nullopt;
  r.plane = *plane;
  r.inliers = selectWithin(frame, candidates, r.plane, o.threshold);
  // Least-squares refits on the inliers while the support grows (PCL's optimised coefficients).
  for (int pass = 0; pass < 3; ++pass) {
    const auto refined = fitPlaneLeastSquares(frame, r.inliers);
    if (!refined) break;
    if (constrained &&
        std::abs(refined->a * o.axis[0] + refined->b * o.axis[1] + refined->c * o.axis[2]) < minAxisCos)
      break;
    std::vector<uint32_t> in = selectWithin(frame, candidates, *refined, o.threshold);
    if (in.size() < r.inliers.size()) break;
    const bool grew = in.size() > r.inliers.size();
    r.plane = *refined;
    r.inliers = std::move(in);
    if (!grew) break;
  }
  return r;
}

}  // namespace lb::plugin
