#include "geometry.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "split_mix64.h"

namespace lb::plugin {
namespace {

std::optional<Plane> planeFromNormal(double nx, double ny, double nz, double px, double py, double pz) {
  const double norm = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (!(norm > 1e-12) || !std::isfinite(norm)) return std::nullopt;
  Plane p{nx / norm, ny / norm, nz / norm, 0};
  if (p.c < 0) {
    p.a = -p.a;
    p.b = -p.b;
    p.c = -p.c;
  }
  p.d = -(p.a * px + p.b * py + p.c * pz);
  return p;
}

}  // namespace

double Plane::tiltDeg() const {
  return std::acos(std::clamp(std::abs(c), 0.0, 1.0)) * 180.0 / M_PI;
}

std::optional<Covariance> covarianceOf(const Frame& frame, std::span<const uint32_t> indices) {
  if (indices.size() < 2) return std::nullopt;
  double mean[3] = {0, 0, 0};
  for (uint32_t i : indices) {
    mean[0] += frame.x[i];
    mean[1] += frame.y[i];
    mean[2] += frame.z[i];
  }
  const double n = static_cast<double>(indices.size());
  for (double& m : mean) m /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (uint32_t i : indices) {
    const Eigen::Vector3d d(frame.x[i] - mean[0], frame.y[i] - mean[1], frame.z[i] - mean[2]);
    cov.noalias() += d * d.transpose();
  }
  cov /= n;
  if (!cov.allFinite()) return std::nullopt;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  if (solver.info() != Eigen::Success) return std::nullopt;
  Covariance c;
  for (int k = 0; k < 3; ++k) {
    c.mean[k] = mean[k];
    c.values[k] = std::max(0.0, solver.eigenvalues()[k]);
    for (int j = 0; j < 3; ++j) c.vectors[k][j] = solver.eigenvectors()(j, k);
  }
  return c;
}

std::optional<Plane> fitPlaneLeastSquares(const Frame& frame, std::span<const uint32_t> indices) {
  if (indices.size() < 3) return std::nullopt;
  const auto cov = covarianceOf(frame, indices);
  // Collinear or coincident points span no plane: the two largest eigenvalues must be non-zero.
  if (!cov || !(cov->values[1] > 1e-12)) return std::nullopt;
  return planeFromNormal(cov->vectors[0][0], cov->vectors[0][1], cov->vectors[0][2], cov->mean[0],
                         cov->mean[1], cov->mean[2]);
}

std::optional<RansacResult> ransacPlane(const Frame& frame, std::span<const uint32_t> candidates,
                                        const RansacOptions& options) {
  const size_t n = candidates.size();
  if (n < 3) return std::nullopt;
  SplitMix64 rng(options.seed);
  const size_t stopCount =
      static_cast<size_t>(std::ceil(std::clamp(options.stopInlierRatio, 0.0, 1.0) * static_cast<double>(n)));
  std::optional<Plane> best;
  size_t bestCount = 0;
  int iterations = 0;
  for (int it = 0; it < options.maxIterations; ++it) {
    ++iterations;
    const uint32_t i0 = candidates[rng.below(n)], i1 = candidates[rng.below(n)],
                   i2 = candidates[rng.below(n)];
    const double ux = frame.x[i1] - frame.x[i0], uy = frame.y[i1] - frame.y[i0],
                 uz = frame.z[i1] - frame.z[i0];
    const double vx = frame.x[i2] - frame.x[i0], vy = frame.y[i2] - frame.y[i0],
                 vz = frame.z[i2] - frame.z[i0];
    const auto plane = planeFromNormal(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx, frame.x[i0],
                                       frame.y[i0], frame.z[i0]);
    if (!plane) continue;  // a degenerate (collinear) sample
    size_t count = 0;
    for (uint32_t i : candidates)
      if (std::abs(plane->signedDistance(frame.x[i], frame.y[i], frame.z[i])) <= options.threshold) ++count;
    if (count > bestCount) {
      bestCount = count;
      best = plane;
      if (bestCount >= stopCount) break;
    }
  }
  if (!best) return std::nullopt;
  auto collect = [&](const Plane& p) {
    std::vector<uint32_t> in;
    in.reserve(bestCount);
    for (uint32_t i : candidates)
      if (std::abs(p.signedDistance(frame.x[i], frame.y[i], frame.z[i])) <= options.threshold)
        in.push_back(i);
    return in;
  };
  RansacResult r{*best, collect(*best), iterations};
  // Least-squares refits on the inliers while the support grows (a sample plane is only as good as its
  // three points; a few refits settle on the plane of all its inliers).
  for (int pass = 0; options.refine && pass < 5; ++pass) {
    const auto refined = fitPlaneLeastSquares(frame, r.inliers);
    if (!refined) break;
    std::vector<uint32_t> in = collect(*refined);
    if (in.size() < r.inliers.size()) break;  // keep a refit only when it does not lose support
    const bool grew = in.size() > r.inliers.size();
    r.plane = *refined;
    r.inliers = std::move(in);
    if (!grew) break;
  }
  return r;
}

std::optional<Plane> planeFromCoefficients(double a, double b, double c, double d) {
  const double norm = std::sqrt(a * a + b * b + c * c);
  if (!(norm > 0) || !std::isfinite(norm) || !std::isfinite(d)) return std::nullopt;
  const double s = c < 0 ? -1.0 / norm : 1.0 / norm;  // a normal pointing up reads naturally
  return Plane{s * a, s * b, s * c, s * d};
}

PlaneOverlay planeOverlay(const std::string& name, const Plane& plane, const Frame& frame,
                          std::span<const uint32_t> indices, double extent) {
  PlaneOverlay o{name, plane.a, plane.b, plane.c, plane.d, {0, 0, 0}, extent};
  if (!indices.empty()) {
    double sum[3] = {0, 0, 0};
    for (uint32_t i : indices) {
      sum[0] += frame.x[i];
      sum[1] += frame.y[i];
      sum[2] += frame.z[i];
    }
    for (int k = 0; k < 3; ++k) o.center[k] = sum[k] / static_cast<double>(indices.size());
  } else {
    // The foot of the origin on the plane.
    o.center = {-plane.d * plane.a, -plane.d * plane.b, -plane.d * plane.c};
  }
  return o;
}

}  // namespace lb::plugin
