#pragma once
// The charts of the Tune dock: the objective against one varied parameter (a curve) or against two (a
// heat map), drawn with VTK's charts (vtkChartXY, vtkChartHistogram2D) in a vtkContextActor of a plain
// vtkRenderer, like the Plots dock's charts (charts.h), so any render window draws them. VTK stays out of
// this header (pimpl).
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class vtkRenderer;

namespace lb::render {

struct TuneCurvePoint {
  double x = 0, y = 0;
  bool best = false;  // drawn again as the "best" series
};

struct TuneChartTexts {
  std::string title, xTitle, yTitle;
  std::string seriesName, bestName;  // curve: legend of the points and of the best one
};

class TuneChart {
 public:
  TuneChart();
  ~TuneChart();
  TuneChart(const TuneChart&) = delete;
  TuneChart& operator=(const TuneChart&) = delete;

  vtkRenderer* renderer() const;

  // One varied parameter: points sorted by x. `xLabels` non-empty: x are indices 0..n-1 named by them
  // (choice or bool parameters).
  void setCurve(std::vector<TuneCurvePoint> points, const TuneChartTexts& texts,
                const std::vector<std::string>& xLabels = {});
  // Two varied parameters: the cell (ix, iy) of the value grid shows values[iy * xLabels.size() + ix];
  // NaN = not run (yet), drawn grey. Cell centres are at integer coordinates (ix, iy).
  void setHeatMap(const std::vector<double>& values, const std::vector<std::string>& xLabels,
                  const std::vector<std::string>& yLabels, const TuneChartTexts& texts);
  bool heatMap() const;
  // Curve: points plotted; heat map: cells with a value.
  size_t size() const;

  // The data coordinates under a point of the render window (pixels, origin bottom-left), after a render;
  // nullopt outside the plot area.
  std::optional<std::array<double, 2>> toData(double px, double py) const;
  // The render-window pixel of data coordinates (inverse of toData), after a render.
  std::optional<std::array<double, 2>> toPixel(double x, double y) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace lb::render
