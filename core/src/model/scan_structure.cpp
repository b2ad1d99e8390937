#include "lidarbench/scan_structure.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lb {
namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
constexpr float kNoReturnRange = 0.05f;  // a point this close to the sensor is a "no return" (Ouster zeros)
constexpr int kMaxRings = 256;
constexpr size_t kMinPoints = 100;
constexpr int kMinCoveredDegrees = 90;    // a spinning sensor at the origin sees all around it
constexpr double kBinDeg = 0.02;          // elevation histogram resolution
constexpr float kFullWeightRange = 3.0f;  // metres
constexpr double kMinPeakShare = 0.05;    // of the taller neighbouring peak
// Rings are tight when the points sit near their laser's elevation: the deviation from the ring centre,
// divided by half the gap to the nearest other ring, has a median below this (uniformly spread
// elevations, as of an airborne tile, give 0.5).
constexpr double kTightMedian = 0.25;
constexpr double kTightP90 = 0.6;

struct Polar {
  std::vector<uint32_t> index;  // points with a return
  std::vector<float> elevation, azimuth, range;
};

Polar polarOf(const Frame& f) {
  Polar p;
  p.index.reserve(f.size());
  p.elevation.reserve(f.size());
  p.azimuth.reserve(f.size());
  p.range.reserve(f.size());
  for (size_t i = 0; i < f.size(); ++i) {
    const float x = f.x[i], y = f.y[i], z = f.z[i];
    const float r2 = x * x + y * y;
    if (r2 + z * z < kNoReturnRange * kNoReturnRange) continue;
    float a = static_cast<float>(std::atan2(-y, x) * kDegPerRad);
    if (a < 0) a += 360.0f;
    if (a >= 360.0f) a = 0.0f;
    p.index.push_back(static_cast<uint32_t>(i));
    p.elevation.push_back(static_cast<float>(std::atan2(z, std::sqrt(r2)) * kDegPerRad));
    p.azimuth.push_back(a);
    p.range.push_back(std::sqrt(r2 + z * z));
  }
  return p;
}

int coveredDegrees(const Polar& p) {
  std::vector<char> seen(360, 0);
  for (float a : p.azimuth) seen[std::min(359, static_cast<int>(a))] = 1;
  return static_cast<int>(std::count(seen.begin(), seen.end(), 1));
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<long>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<size_t>(k)];
}

// Whether the points sit near their ring's centre elevation (see kTightMedian). `centres` ascending.
bool ringsAreTight(const Polar& p, const std::vector<uint16_t>& ringOf, const std::vector<double>& centres) {
  if (centres.size() < 2) return false;
  std::vector<double> halfGap(centres.size());
  for (size_t k = 0; k < centres.size(); ++k) {
    double g = 1e9;
    if (k > 0) g = std::min(g, centres[k] - centres[k - 1]);
    if (k + 1 < centres.size()) g = std::min(g, centres[k + 1] - centres[k]);
    halfGap[k] = std::max(g / 2.0, 1e-3);
  }
  std::vector<double> dev;
  const size_t stride = std::max<size_t>(1, p.index.size() / 20000);
  dev.reserve(p.index.size() / stride + 1);
  for (size_t j = 0; j < p.index.size(); j += stride) {
    const uint16_t r = ringOf[j];
    dev.push_back(std::abs(p.elevation[j] - centres[r]) / halfGap[r]);
  }
  return quantile(dev, 0.5) < kTightMedian && quantile(dev, 0.9) < kTightP90;
}

// Nearest elevation of the sensor's own table.
std::optional<std::vector<uint16_t>> ringsFromTable(const Polar& p, std::vector<double> table) {
  std::sort(table.begin(), table.end());
  if (table.size() < 2 || table.size() > kMaxRings) return std::nullopt;
  std::vector<double> bounds;
  for (size_t k = 0; k + 1 < table.size(); ++k) bounds.push_back((table[k] + table[k + 1]) / 2);
  std::vector<uint16_t> ring(p.index.size());
  for (size_t j = 0; j < ring.size(); ++j)
    ring[j] = static_cast<uint16_t>(std::upper_bound(bounds.begin(), bounds.end(), p.elevation[j]) -
                                    bounds.begin());
  if (!ringsAreTight(p, ring, table)) return std::nullopt;
  return ring;
}

// Files that store one laser's revolution after another (KITTI): the azimuth, unwrapped along the point
// order, turns several times; each turn is one laser, ranked by its median elevation.
std::optional<std::vector<uint16_t>> ringsFromScanLines(const Polar& p, int& rings) {
  const size_t n = p.index.size();
  std::vector<double> turn(n);
  double acc = 0;
  for (size_t j = 1; j < n; ++j) {
    double d = p.azimuth[j] - p.azimuth[j - 1];
    if (d > 180) d -= 360;
    if (d < -180) d += 360;
    acc += d;
    turn[j] = acc;
  }
  const double sign = acc < 0 ? -1.0 : 1.0;
  const int lines = static_cast<int>(std::floor(sign * acc / 360.0)) + 1;
  if (sign * acc < 1.5 * 360.0 || lines > kMaxRings) return std::nullopt;
  std::vector<uint16_t> line(n);
  for (size_t j = 0; j < n; ++j)
    line[j] =
        static_cast<uint16_t>(std::clamp(static_cast<int>(std::floor(sign * turn[j] / 360.0)), 0, lines - 1));
  std::vector<std::vector<double>> elevations(static_cast<size_t>(lines));
  for (size_t j = 0; j < n; ++j) elevations[line[j]].push_back(p.elevation[j]);
  std::vector<double> median(static_cast<size_t>(lines), 0.0);
  for (int l = 0; l < lines; ++l)
    median[static_cast<size_t>(l)] = quantile(elevations[static_cast<size_t>(l)], 0.5);
  std::vector<int> order(static_cast<size_t>(lines));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return median[static_cast<size_t>(a)] < median[static_cast<size_t>(b)];
  });
  std::vector<uint16_t> rankOf(static_cast<size_t>(lines));
  std::vector<double> centres(static_cast<size_t>(lines));
  for (int k = 0; k < lines; ++k) {
    rankOf[static_cast<size_t>(order[static_cast<size_t>(k)])] = static_cast<uint16_t>(k);
    centres[static_cast<size_t>(k)] = median[static_cast<size_t>(order[static_cast<size_t>(k)])];
  }
  // Each line's own spread must be small against the spacing of the lasers (one laser per turn).
  std::vector<double> spread;
  for (int l = 0; l < lines; ++l) {
    auto& e = elevations[static_cast<size_t>(l)];
    if (e.size() < 10) continue;
    for (double& v : e) v = std::abs(v - median[static_cast<size_t>(l)]);
    spread.push_back(quantile(e, 0.5));
  }
  const double meanGap = (centres.back() - centres.front()) / std::max(1, lines - 1);
  if (spread.empty() || !(quantile(spread, 0.5) < 0.5 * meanGap + 0.05)) return std::nullopt;
  for (uint16_t& l : line) l = rankOf[l];
  rings = lines;
  return line;
}

// Peaks of the elevation histogram, merged until a clear valley separates every neighbouring pair.
std::vector<int> histogramPeaks(const std::vector<double>& h) {
  const int bins = static_cast<int>(h.size());
  double total = std::accumulate(h.begin(), h.end(), 0.0);
  const double minPeak = std::max(2.0, total * 2e-4);
  std::vector<int> peaks;
  auto valley = [&](int a, int b) {
    double v = h[static_cast<size_t>(a)];
    for (int k = a; k <= b; ++k) v = std::min(v, h[static_cast<size_t>(k)]);
    return v;
  };
  for (int b = 1; b + 1 < bins; ++b) {
    const double v = h[static_cast<size_t>(b)];
    if (v < minPeak || v <= h[static_cast<size_t>(b - 1)] || v < h[static_cast<size_t>(b + 1)]) continue;
    bool keep = true;
    while (keep && !peaks.empty()) {
      const int top = peaks.back();
      const double lower = std::min(h[static_cast<size_t>(top)], v);
      if (valley(top, b) <= 0.5 * lower) break;  // a real valley: two lasers
      if (h[static_cast<size_t>(top)] >= v)
        keep = false;  // one laser's ragged top: keep the taller peak
      else
        peaks.pop_back();
    }
    if (keep) peaks.push_back(b);
  }
  return peaks;
}

std::optional<std::vector<uint16_t>> ringsFromElevationClusters(const Polar& p, int& rings) {
  const int bins = static_cast<int>(std::lround(180.0 / kBinDeg)) + 1;
  std::vector<double> raw(static_cast<size_t>(bins), 0.0), h(static_cast<size_t>(bins), 0.0);
  auto binOf = [&](double e) {
    return std::clamp(static_cast<int>(std::lround((e + 90.0) / kBinDeg)), 0, bins - 1);
  };
  // Near points weigh less: a laser's vertical offset from the optical centre moves their elevation
  // (11 mm is 0.6° at 1 m on a VLP-16), spreading stray specks beside the laser's peak.
  for (size_t j = 0; j < p.elevation.size(); ++j)
    raw[static_cast<size_t>(binOf(p.elevation[j]))] += std::min(1.0f, p.range[j] / kFullWeightRange);
  const double kernel[5] = {1, 2, 3, 2, 1};
  for (int b = 0; b < bins; ++b)
    for (int k = -2; k <= 2; ++k)
      if (b + k >= 0 && b + k < bins)
        h[static_cast<size_t>(b)] += kernel[k + 2] * raw[static_cast<size_t>(b + k)] / 9.0;
  std::vector<int> peaks = histogramPeaks(h);
  // A speck beside a laser's peak (its near points) is no laser of its own.
  std::vector<int> kept;
  for (size_t k = 0; k < peaks.size(); ++k) {
    double neighbour = 0;
    if (k > 0) neighbour = std::max(neighbour, h[static_cast<size_t>(peaks[k - 1])]);
    if (k + 1 < peaks.size()) neighbour = std::max(neighbour, h[static_cast<size_t>(peaks[k + 1])]);
    if (h[static_cast<size_t>(peaks[k])] >= kMinPeakShare * neighbour) kept.push_back(peaks[k]);
  }
  peaks = std::move(kept);
  if (peaks.size() < 2 || peaks.size() > kMaxRings) return std::nullopt;
  std::vector<double> bounds, centres;
  for (size_t k = 0; k < peaks.size(); ++k) {
    centres.push_back(peaks[k] * kBinDeg - 90.0);
    if (k + 1 == peaks.size()) break;
    int low = peaks[k];
    for (int b = peaks[k]; b <= peaks[k + 1]; ++b)
      if (h[static_cast<size_t>(b)] < h[static_cast<size_t>(low)]) low = b;
    bounds.push_back(low * kBinDeg - 90.0);
  }
  std::vector<uint16_t> ring(p.index.size());
  for (size_t j = 0; j < ring.size(); ++j)
    ring[j] = static_cast<uint16_t>(std::upper_bound(bounds.begin(), bounds.end(), p.elevation[j]) -
                                    bounds.begin());
  if (!ringsAreTight(p, ring, centres)) return std::nullopt;
  rings = static_cast<int>(peaks.size());
  return ring;
}

}  // namespace

std::optional<ScanStructure> reconstructScanStructure(const Frame& frame,
                                                      const std::vector<double>& elevationsDeg,
                                                      std::string* why) {
  const auto refuse = [&](const std::string& text) -> std::optional<ScanStructure> {
    if (why) *why = text;
    return std::nullopt;
  };
  if (frame.origin != Vec3d{0.0, 0.0, 0.0})
    return refuse(QCoreApplication::translate(
                      "lb::ScanStructure", "its coordinates are relative to a survey origin, not to a sensor")
                      .toStdString());
  const Polar p = polarOf(frame);
  if (p.index.size() < kMinPoints)
    return refuse(QCoreApplication::translate("lb::ScanStructure", "it has too few points with a return")
                      .toStdString());
  if (coveredDegrees(p) < kMinCoveredDegrees)
    return refuse(QCoreApplication::translate(
                      "lb::ScanStructure", "its points do not surround the origin as a spinning sensor's do")
                      .toStdString());
  ScanStructure s;
  std::optional<std::vector<uint16_t>> ring;
  if (!elevationsDeg.empty() && (ring = ringsFromTable(p, elevationsDeg))) {
    s.rings = static_cast<int>(elevationsDeg.size());
    s.method = "sensor_table";
  } else if ((ring = ringsFromScanLines(p, s.rings))) {
    s.method = "scan_lines";
  } else if ((ring = ringsFromElevationClusters(p, s.rings))) {
    s.method = "elevation_clusters";
  } else {
    return refuse(QCoreApplication::translate("lb::ScanStructure",
                                              "the elevations of its points do not cluster into laser rings")
                      .toStdString());
  }
  s.ring.assign(frame.size(), kNoRing);
  s.azimuth.assign(frame.size(), 0.0f);
  for (size_t j = 0; j < p.index.size(); ++j) {
    s.ring[p.index[j]] = (*ring)[j];
    s.azimuth[p.index[j]] = p.azimuth[j];
  }
  return s;
}

void applyScanStructure(Frame& frame, const ScanStructure& s) {
  frame.ring = s.ring;
  frame.attributes |= Frame::kRing;
  if (!frame.has(Frame::kAzimuth)) {
    frame.azimuth = s.azimuth;
    frame.attributes |= Frame::kAzimuth;
  }
}

}  // namespace lb
