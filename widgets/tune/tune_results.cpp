#include "tune/tune_results.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lb {

namespace {
bool isNumeric(const ParameterValue& v) {
  return std::holds_alternative<int64_t>(v) || std::holds_alternative<double>(v);
}
double asDouble(const ParameterValue& v) {
  if (const auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
  if (const auto* d = std::get_if<double>(&v)) return *d;
  return 0;
}
}  // namespace

std::vector<std::string> TuneResults::Axis::labels() const {
  std::vector<std::string> out;
  for (const ParameterValue& v : values) out.push_back(valueToString(v));
  return out;
}

std::optional<size_t> TuneResults::Axis::indexOf(const ParameterValue& v) const {
  for (size_t i = 0; i < values.size(); ++i)
    if (values[i] == v) return i;
  return std::nullopt;
}

void TuneResults::reset(std::vector<tune::VariedParameter> varied) {
  varied_ = std::move(varied);
  rows_.clear();
  finalBest_.reset();
  finished_ = false;
}

size_t TuneResults::add(const tune::SweepRow& row) {
  const auto at = std::lower_bound(rows_.begin(), rows_.end(), row.combination,
                                   [](const tune::SweepRow& r, int64_t c) { return r.combination < c; });
  if (at != rows_.end() && at->combination == row.combination) {
    *at = row;
    return static_cast<size_t>(at - rows_.begin());
  }
  const auto position = at - rows_.begin();  // before the insert, which may reallocate
  rows_.insert(at, row);
  return static_cast<size_t>(position);
}

void TuneResults::setFinalBest(std::optional<int64_t> combination) {
  finalBest_ = combination;
  finished_ = true;
}

std::optional<int64_t> TuneResults::best() const {
  if (finished_) return finalBest_;
  std::optional<int64_t> best;
  double value = -std::numeric_limits<double>::infinity();
  for (const tune::SweepRow& r : rows_)
    if (r.eligible && r.train.objective && *r.train.objective > value)
      value = *r.train.objective, best = r.combination;
  return best;
}

std::optional<size_t> TuneResults::indexOf(int64_t combination) const {
  const auto at = std::lower_bound(rows_.begin(), rows_.end(), combination,
                                   [](const tune::SweepRow& r, int64_t c) { return r.combination < c; });
  if (at == rows_.end() || at->combination != combination) return std::nullopt;
  return static_cast<size_t>(at - rows_.begin());
}

const tune::SweepRow* TuneResults::find(int64_t combination) const {
  const auto i = indexOf(combination);
  return i ? &rows_[*i] : nullptr;
}

ParameterValues TuneResults::valuesOf(const tune::SweepRow& row) const {
  ParameterValues out;
  for (size_t k = 0; k < varied_.size() && k < row.values.size(); ++k) out.set(varied_[k].key, row.values[k]);
  return out;
}

TuneResults::Axis TuneResults::axis(size_t k) const {
  Axis a;
  // The planned values first (a heat map shows the whole grid from the start), then those refine adds.
  const auto take = [&](const ParameterValue& v) {
    if (!a.indexOf(v)) a.values.push_back(v);
  };
  for (const ParameterValue& v : varied_[k].values) take(v);
  for (const tune::SweepRow& r : rows_)
    if (k < r.values.size()) take(r.values[k]);
  a.numeric = !a.values.empty() && std::all_of(a.values.begin(), a.values.end(), isNumeric);
  if (a.numeric)
    std::sort(a.values.begin(), a.values.end(),
              [](const ParameterValue& x, const ParameterValue& y) { return asDouble(x) < asDouble(y); });
  return a;
}

double TuneResults::coordinate(const Axis& a, const ParameterValue& v) const {
  if (a.numeric && varied_.size() == 1) return asDouble(v);
  return static_cast<double>(a.indexOf(v).value_or(0));
}

void TuneResults::draw(render::TuneChart& chart, const render::TuneChartTexts& texts) const {
  if (varied_.empty()) return;
  const std::optional<int64_t> bestRow = best();
  if (varied_.size() == 1) {
    const Axis a = axis(0);
    std::vector<render::TuneCurvePoint> points;
    for (const tune::SweepRow& r : rows_)
      if (r.train.objective && !r.values.empty())
        points.push_back({coordinate(a, r.values[0]), *r.train.objective, bestRow == r.combination});
    chart.setCurve(std::move(points), texts, a.numeric ? std::vector<std::string>{} : a.labels());
    return;
  }
  const Axis ax = axis(0), ay = axis(1);
  std::vector<double> cells(ax.values.size() * ay.values.size(), std::numeric_limits<double>::quiet_NaN());
  for (const tune::SweepRow& r : rows_) {
    if (r.values.size() < 2 || !r.train.objective) continue;
    const auto ix = ax.indexOf(r.values[0]), iy = ay.indexOf(r.values[1]);
    if (ix && iy) cells[*iy * ax.values.size() + *ix] = *r.train.objective;
  }
  chart.setHeatMap(cells, ax.labels(), ay.labels(), texts);
}

std::optional<int64_t> TuneResults::combinationAt(double x, double y) const {
  if (varied_.empty() || rows_.empty()) return std::nullopt;
  if (varied_.size() == 1) {
    const Axis a = axis(0);
    std::optional<int64_t> nearest;
    double distance = std::numeric_limits<double>::infinity();
    for (const tune::SweepRow& r : rows_) {
      if (!r.train.objective || r.values.empty()) continue;
      const double d = std::abs(coordinate(a, r.values[0]) - x);
      if (d < distance) distance = d, nearest = r.combination;
    }
    return nearest;
  }
  const Axis ax = axis(0), ay = axis(1);
  const long ix = std::lround(x), iy = std::lround(y);
  if (ix < 0 || iy < 0 || ix >= static_cast<long>(ax.values.size()) ||
      iy >= static_cast<long>(ay.values.size()))
    return std::nullopt;
  for (const tune::SweepRow& r : rows_)
    if (r.values.size() >= 2 && r.values[0] == ax.values[static_cast<size_t>(ix)] &&
        r.values[1] == ay.values[static_cast<size_t>(iy)])
      return r.combination;
  return std::nullopt;
}

std::optional<std::array<double, 2>> TuneResults::positionOf(int64_t combination) const {
  const tune::SweepRow* r = find(combination);
  if (!r || r->values.empty()) return std::nullopt;
  if (varied_.size() == 1) {
    if (!r->train.objective) return std::nullopt;
    return std::array<double, 2>{coordinate(axis(0), r->values[0]), *r->train.objective};
  }
  const Axis ax = axis(0), ay = axis(1);
  const auto ix = ax.indexOf(r->values[0]), iy = ay.indexOf(r->values[1]);
  if (!ix || !iy) return std::nullopt;
  return std::array<double, 2>{static_cast<double>(*ix), static_cast<double>(*iy)};
}

}  // namespace lb
