#include "dot_product.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <limits>

namespace lb::plugin {
namespace {

constexpr int kMaxRings = 256;
constexpr double kMinColumnWidthDeg = 0.05;
constexpr double kMaxColumnWidthDeg = 10.0;

double azimuthOf(const Frame& frame, size_t i) {
  double a = frame.has(Frame::kAzimuth) ? frame.azimuth[i] : std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(a))
    a = std::atan2(frame.y[i], frame.x[i]) * 180.0 / M_PI;  // no firing azimuth: the point's
  if (a >= 0.0 && a < 360.0) return a;                      // the usual case, without the slow fmod
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360.0 : a;
}

// The scan's azimuth step: the median spacing of the ring with the most points.
double estimateColumnWidth(const Frame& frame, const std::vector<float>& azimuth, int rings) {
  std::vector<int> counts(static_cast<size_t>(rings), 0);
  for (size_t i = 0; i < frame.size(); ++i)
    if (frame.ring[i] != kNoRing) ++counts[frame.ring[i]];
  const int ring = static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
  std::vector<double> az;
  az.reserve(static_cast<size_t>(counts[static_cast<size_t>(ring)]));
  for (size_t i = 0; i < frame.size(); ++i)
    if (frame.ring[i] == ring) az.push_back(azimuth[i]);
  std::sort(az.begin(), az.end());
  std::vector<double> steps;
  steps.reserve(az.size());
  for (size_t k = 1; k < az.size(); ++k)
    if (az[k] - az[k - 1] > 1e-3) steps.push_back(az[k] - az[k - 1]);
  if (steps.empty()) return kMaxColumnWidthDeg;
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  return steps[steps.size() / 2];
}

}  // namespace

std::optional<ColumnTable> buildColumns(const Frame& frame, double columnWidthDeg, std::string& why) {
  if (!frame.has(Frame::kRing)) {
    why =
        QCoreApplication::translate(
            "lb::GroundDotProduct",
            "the frame has no ring numbers: the dot-product method needs a ring-organised scan (Velodyne or "
            "simulated)")
            .toStdString();
    return std::nullopt;
  }
  // Points without a ring (no return: an Ouster zero) belong to no column.
  int rings = 0;
  for (uint16_t r : frame.ring) {
    if (r == kNoRing) continue;
    if (r >= kMaxRings) {
      why =
          QCoreApplication::translate("lb::GroundDotProduct",
                                      "a point has ring %1: the dot-product method handles at most %2 rings")
              .arg(r)
              .arg(kMaxRings)
              .toStdString();
      return std::nullopt;
    }
    rings = std::max(rings, static_cast<int>(r) + 1);
  }
  if (rings == 0) {
    why = QCoreApplication::translate("lb::GroundDotProduct", "no point of the frame has a ring number")
              .toStdString();
    return std::nullopt;
  }
  ColumnTable t;
  t.rings = rings;
  std::vector<float> azimuth(frame.size());
  for (size_t i = 0; i < frame.size(); ++i) azimuth[i] = static_cast<float>(azimuthOf(frame, i));
  t.widthDeg = columnWidthDeg > 0 ? columnWidthDeg : estimateColumnWidth(frame, azimuth, rings);
  t.widthDeg = std::clamp(t.widthDeg, kMinColumnWidthDeg, kMaxColumnWidthDeg);
  t.columns = static_cast<int>(std::ceil(360.0 / t.widthDeg - 1e-9));

  // Each laser fires at its own offset within a firing sequence: align every ring's azimuth phase to the
  // lowest ring's, so the points of one firing land in one column and a ring never lands twice in one.
  std::vector<double> sumCos(static_cast<size_t>(rings), 0.0), sumSin(static_cast<size_t>(rings), 0.0);
  // Every 4th point of each ring is plenty for a mean phase.
  std::vector<uint32_t> seen(static_cast<size_t>(rings), 0);
  for (size_t i = 0; i < frame.size(); ++i) {
    if (frame.ring[i] == kNoRing || seen[frame.ring[i]]++ % 4 != 0) continue;
    const double phase = 2.0 * M_PI * (azimuth[i] / t.widthDeg);
    sumCos[frame.ring[i]] += std::cos(phase);
    sumSin[frame.ring[i]] += std::sin(phase);
  }
  std::vector<double> shift(static_cast<size_t>(rings), 0.0);  // in column widths
  int reference = -1;
  for (int r = 0; r < rings && reference < 0; ++r)
    if (sumCos[static_cast<size_t>(r)] != 0.0 || sumSin[static_cast<size_t>(r)] != 0.0) reference = r;
  const double refPhase = reference < 0 ? 0.0
                                        : std::atan2(sumSin[static_cast<size_t>(reference)],
                                                     sumCos[static_cast<size_t>(reference)]);
  for (int r = 0; r < rings; ++r) {
    const size_t k = static_cast<size_t>(r);
    double rel = (sumCos[k] == 0.0 && sumSin[k] == 0.0) ? 0.0 : std::atan2(sumSin[k], sumCos[k]) - refPhase;
    rel = std::remainder(rel, 2.0 * M_PI);  // (-π, π]
    shift[k] = (refPhase + rel) / (2.0 * M_PI);
  }

  t.cells.assign(static_cast<size_t>(t.columns) * static_cast<size_t>(rings), -1);
  for (size_t i = 0; i < frame.size(); ++i) {
    const int r = frame.ring[i];
    if (r == kNoRing) continue;
    long col = std::lround(azimuth[i] / t.widthDeg - shift[static_cast<size_t>(r)]);
    col %= t.columns;
    if (col < 0) col += t.columns;
    int32_t& cell = t.cells[static_cast<size_t>(col) * static_cast<size_t>(rings) + static_cast<size_t>(r)];
    if (cell < 0) {
      cell = static_cast<int32_t>(i);
    } else {  // a second return or a duplicate: keep the nearer one (the first surface the beam met)
      const size_t j = static_cast<size_t>(cell);
      const double ri = frame.x[i] * frame.x[i] + frame.y[i] * frame.y[i] + frame.z[i] * frame.z[i];
      const double rj = frame.x[j] * frame.x[j] + frame.y[j] * frame.y[j] + frame.z[j] * frame.z[j];
      if (ri < rj) cell = static_cast<int32_t>(i);
    }
  }
  return t;
}

std::vector<uint32_t> dotProductWalk(const Frame& frame, const ColumnTable& columns, double thresholdVal,
                                     double xThresh) {
  std::vector<uint32_t> ground;
  struct P {
    double u, v;  // the column's plane: outward horizontal distance, height
    uint32_t index;
  };
  std::vector<P> pts;
  pts.reserve(static_cast<size_t>(columns.rings));
  for (int c = 0; c < columns.columns; ++c) {
    pts.clear();
    for (int r = 0; r < columns.rings; ++r) {
      const int32_t i = columns.at(c, r);
      if (i < 0) continue;
      const size_t k = static_cast<size_t>(i);
      const double x = frame.x[k], y = frame.y[k];
      pts.push_back(
          {std::sqrt(x * x + y * y), frame.z[k], static_cast<uint32_t>(i)});  // (std::hypot is slow)
    }
    if (pts.size() < 5) continue;  // three dot products need five points
    double memory[3] = {0, 0, 0};
    int remembered = 0;
    double prevEu = 0, prevEv = 0;
    bool outwardSoFar = true;  // every step of the first window moved outward by more than x_thresh
    for (size_t k = 0; k + 1 < pts.size(); ++k) {
      const double du = pts[k + 1].u - pts[k].u, dv = pts[k + 1].v - pts[k].v;
      const double len = std::sqrt(du * du + dv * dv);
      if (!(len > 1e-9)) break;  // coincident points give no direction
      const double eu = du / len, ev = dv / len;
      const bool outward = du > xThresh;
      if (k == 0) {
        prevEu = eu;
        prevEv = ev;
        outwardSoFar = outward;
        continue;
      }
      memory[remembered % 3] = prevEu * eu + prevEv * ev;
      ++remembered;
      prevEu = eu;
      prevEv = ev;
      if (remembered < 3) {
        outwardSoFar = outwardSoFar && outward;
        continue;
      }
      const bool pass = memory[0] + memory[1] + memory[2] > thresholdVal && outward;
      if (remembered == 3) {
        if (!pass || !outwardSoFar) break;
        for (size_t j = 0; j <= k + 1; ++j) ground.push_back(pts[j].index);  // the first window, P0…P4
      } else {
        if (!pass) break;
        ground.push_back(pts[k + 1].index);
      }
    }
  }
  return ground;
}

}  // namespace lb::plugin
