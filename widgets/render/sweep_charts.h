#pragma once
// The plots of a parameter sweep (lidarbench-cli sweep's plots/, the GUI's Tune dock): curves and
// scatters (objective vs a parameter, precision-recall, the Pareto set) and a heat map of two parameters,
// drawn with VTK's charts (vtkChartXY, vtkChartHistogram2D) in a vtkContextActor of a plain vtkRenderer
// like render::Chart. This header keeps VTK out (pimpl).
#include <memory>
#include <string>
#include <vector>

#include "lidarbench/tune/sweep.h"

class vtkRenderer;

namespace lb::render {

struct XYSeries {
  std::string name;
  std::vector<double> x, y;
  bool line = true;  // false: markers only
};

// Axis ticks at given positions with given texts (a parameter's values, choices).
struct AxisTicks {
  std::vector<double> positions;
  std::vector<std::string> labels;
};

class SweepChart {
 public:
  SweepChart();
  ~SweepChart();
  SweepChart(const SweepChart&) = delete;
  SweepChart& operator=(const SweepChart&) = delete;

  vtkRenderer* renderer() const;
  void setSeries(const std::vector<XYSeries>& series, const std::string& title, const std::string& xTitle,
                 const std::string& yTitle, const AxisTicks& xTicks = {});
  // values[iy * nx + ix] for nx = xTicks.positions.size(), ny = yTicks.positions.size(); NaN = no value.
  void setHeatMap(const std::vector<double>& values, const AxisTicks& xTicks, const AxisTicks& yTicks,
                  const std::string& title, const std::string& xTitle, const std::string& yTitle);
  // Series (XY) or cells (heat map) plotted.
  size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

// The charts of a sweep's output, each with its file name: objective_vs_<key>.png per varied parameter,
// precision_recall.png, heatmap_<k1>_<k2>.png (two or more varied parameters), pareto.png.
std::vector<std::pair<std::string, std::unique_ptr<SweepChart>>> sweepCharts(const tune::SweepPlotInput& in);

}  // namespace lb::render
