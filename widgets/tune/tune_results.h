#pragma once
// The combinations of a Tune dock sweep as they finish: ordered by combination index, the running best,
// and what the chart shows (objective against one parameter, or a heat map over two) with the way back
// from a clicked place of the chart to a combination.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lidarbench/tune/sweep.h"
#include "render/tune_chart.h"

namespace lb {

class TuneResults {
 public:
  void reset(std::vector<tune::VariedParameter> varied);
  // Returns the row's position in rows().
  size_t add(const tune::SweepRow& row);
  // The sweep's own choice once it finished (eligibility, --max-ms); until then the highest objective.
  void setFinalBest(std::optional<int64_t> combination);
  std::optional<int64_t> best() const;

  const std::vector<tune::VariedParameter>& varied() const { return varied_; }
  const std::vector<tune::SweepRow>& rows() const { return rows_; }
  const tune::SweepRow* find(int64_t combination) const;
  // Position of a combination in rows() (the results table shows them in this order).
  std::optional<size_t> indexOf(int64_t combination) const;
  // The varied keys with the row's values.
  ParameterValues valuesOf(const tune::SweepRow& row) const;

  void draw(render::TuneChart& chart, const render::TuneChartTexts& texts) const;
  // The combination drawn at data coordinates of the chart (nearest point of a curve, the cell of a heat
  // map); nullopt when none is there.
  std::optional<int64_t> combinationAt(double x, double y) const;
  // Where the chart draws a combination (data coordinates).
  std::optional<std::array<double, 2>> positionOf(int64_t combination) const;

 private:
  struct Axis {
    bool numeric = false;
    std::vector<ParameterValue> values;  // distinct; ascending when numeric
    std::vector<std::string> labels() const;
    std::optional<size_t> indexOf(const ParameterValue& v) const;
  };
  Axis axis(size_t k) const;
  double coordinate(const Axis& axis, const ParameterValue& v) const;

  std::vector<tune::VariedParameter> varied_;
  std::vector<tune::SweepRow> rows_;
  std::optional<int64_t> finalBest_;
  bool finished_ = false;
};

}  // namespace lb
