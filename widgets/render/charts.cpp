#include "render/charts.h"

#include <vtkAxis.h>
#include <vtkChartBox.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlot.h>
#include <vtkPlotBox.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lb::render {

std::array<double, 5> fiveNumbers(std::vector<double> v) {
  if (v.empty()) return {0, 0, 0, 0, 0};
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    const double pos = q * static_cast<double>(v.size() - 1);
    const size_t lo = static_cast<size_t>(std::floor(pos));
    const size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  return {v.front(), at(0.25), at(0.5), at(0.75), v.back()};
}

namespace {
// TP green, FN blue, FP red: the colours of the errors mode.
constexpr unsigned char kOutcomeColors[3][3] = {{40, 200, 70}, {40, 110, 255}, {235, 40, 40}};
// A qualitative palette (colour-blind safe, Okabe-Ito).
constexpr unsigned char kPalette[][3] = {{0, 114, 178},  {230, 159, 0}, {0, 158, 115},  {204, 121, 167},
                                         {86, 180, 233}, {213, 94, 0},  {240, 228, 66}, {120, 120, 120}};
}  // namespace

struct Chart::Impl {
  Kind kind;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkContextActor> actor;
  vtkNew<vtkChartBox> box;
  vtkNew<vtkChartXY> xy;
  size_t size = 0;
  std::array<size_t, 3> objectCounts{0, 0, 0};
  size_t regionSegments = 0;
  std::string description;
  double extent = 10;           // object map: half the shorter axis span, metres
  double plotW = 4, plotH = 3;  // plot area estimate (pixels) for the equal aspect

  // Both axes centred on the sensor with the same metres per pixel.
  void applyObjectMapRanges() {
    const double e = extent > 0 ? extent : 10;
    const double ex = plotW >= plotH ? e * plotW / plotH : e, ey = plotH > plotW ? e * plotH / plotW : e;
    xy->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    xy->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
    xy->GetAxis(vtkAxis::BOTTOM)->SetRange(-ex, ex);
    xy->GetAxis(vtkAxis::LEFT)->SetRange(-ey, ey);
  }

  explicit Impl(Kind k) : kind(k) {
    renderer->SetBackground(1.0, 1.0, 1.0);
    renderer->AddActor(actor);
    actor->GetScene()->SetRenderer(renderer);
    if (kind == Kind::StageTimes)
      actor->GetScene()->AddItem(box);
    else
      actor->GetScene()->AddItem(xy);
    for (vtkChart* c : {static_cast<vtkChart*>(box.GetPointer()), static_cast<vtkChart*>(xy.GetPointer())}) {
      c->GetTitleProperties()->SetFontSize(15);
      c->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
    }
    xy->SetShowLegend(true);
  }
};

Chart::Chart(Kind kind) : d_(std::make_unique<Impl>(kind)) {}
Chart::~Chart() = default;

vtkRenderer* Chart::renderer() const {
  return d_->renderer;
}
Chart::Kind Chart::kind() const {
  return d_->kind;
}
size_t Chart::size() const {
  return d_->size;
}
std::array<size_t, 3> Chart::objectCounts() const {
  return d_->objectCounts;
}
size_t Chart::regionSegments() const {
  return d_->regionSegments;
}

std::array<double, 2> Chart::objectMapSpans() const {
  vtkAxis* x = d_->xy->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* y = d_->xy->GetAxis(vtkAxis::LEFT);
  return {x->GetMaximum() - x->GetMinimum(), y->GetMaximum() - y->GetMinimum()};
}

const std::string& Chart::description() const {
  return d_->description;
}

void Chart::setViewport(int width, int height) {
  if (width <= 0 || height <= 0) return;
  if (d_->kind != Kind::ObjectMap) return;
  // Before VTK lays the chart out: the plot area is the viewport less the axes, title and legend.
  d_->plotW = std::max(40, width - 90);
  d_->plotH = std::max(40, height - 110);
  d_->applyObjectMapRanges();
}

bool Chart::equalizeAspect() {
  if (d_->kind != Kind::ObjectMap) return false;
  float* x1 = d_->xy->GetAxis(vtkAxis::BOTTOM)->GetPoint1();
  float* x2 = d_->xy->GetAxis(vtkAxis::BOTTOM)->GetPoint2();
  float* y1 = d_->xy->GetAxis(vtkAxis::LEFT)->GetPoint1();
  float* y2 = d_->xy->GetAxis(vtkAxis::LEFT)->GetPoint2();
  const double w = std::abs(x2[0] - x1[0]), h = std::abs(y2[1] - y1[1]);
  if (w < 10 || h < 10) return false;
  const bool changed = std::abs(w / h - d_->plotW / d_->plotH) > 0.01 * (d_->plotW / d_->plotH);
  d_->plotW = w;
  d_->plotH = h;
  if (changed) d_->applyObjectMapRanges();
  return changed;
}

void Chart::setStageTimes(const std::vector<BoxSeries>& stages, const std::string& title,
                          const std::string& yTitle) {
  vtkChartBox* chart = d_->box;
  vtkNew<vtkTable> table;
  vtkNew<vtkStringArray> labels;
  labels->SetNumberOfValues(static_cast<vtkIdType>(stages.size()));
  for (size_t i = 0; i < stages.size(); ++i) {
    vtkNew<vtkDoubleArray> column;
    column->SetName(stages[i].label.c_str());
    column->SetNumberOfValues(5);
    const std::array<double, 5> five = fiveNumbers(stages[i].values);
    for (vtkIdType r = 0; r < 5; ++r) column->SetValue(r, five[static_cast<size_t>(r)]);
    table->AddColumn(column);
    labels->SetValue(static_cast<vtkIdType>(i), stages[i].label);
  }
  chart->GetPlot(0)->SetInputData(table);
  chart->GetPlot(0)->SetLabels(labels);
  if (auto* plot = vtkPlotBox::SafeDownCast(chart->GetPlot(0))) {
    // A table sized for these stages: VTK's default one keeps the size of the first (empty) plot and
    // warns "Index N is greater than the number of colors" on every paint.
    vtkNew<vtkLookupTable> lut;
    lut->SetNumberOfTableValues(static_cast<vtkIdType>(std::max<size_t>(stages.size(), 1)));
    lut->Build();
    plot->SetLookupTable(lut);
    for (size_t i = 0; i < stages.size(); ++i) {
      const unsigned char* c = kPalette[i % std::size(kPalette)];
      double rgb[3] = {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0};
      plot->SetColumnColor(stages[i].label, rgb);
    }
  }
  chart->SetColumnVisibilityAll(true);
  chart->SetTitle(title);
  chart->GetYAxis()->SetTitle(yTitle);
  d_->description = title;
  for (const BoxSeries& st : stages) {
    const std::array<double, 5> f = fiveNumbers(st.values);
    char line[200];
    std::snprintf(line, sizeof line, "\n%s: min %.2f, median %.2f, max %.2f %s (quartiles %.2f-%.2f)",
                  st.label.c_str(), f[0], f[2], f[4], yTitle.c_str(), f[1], f[3]);
    d_->description += line;
  }
  chart->Update();
  d_->size = stages.size();
}

void Chart::setFrameCounts(const std::vector<FrameCounts>& frames, const std::string& title,
                           const std::array<std::string, 3>& names, const std::string& xTitle) {
  vtkChartXY* chart = d_->xy;
  chart->ClearPlots();
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x;
  x->SetName(xTitle.c_str());
  table->AddColumn(x);
  for (const std::string& n : names) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(n.c_str());
    table->AddColumn(a);
  }
  table->SetNumberOfRows(static_cast<vtkIdType>(frames.size()));
  for (size_t r = 0; r < frames.size(); ++r) {
    const auto row = static_cast<vtkIdType>(r);
    table->SetValue(row, 0, frames[r].frame);
    table->SetValue(row, 1, frames[r].tp);
    table->SetValue(row, 2, frames[r].fn);
    table->SetValue(row, 3, frames[r].fp);
  }
  const auto& colors = kOutcomeColors;
  if (!frames.empty()) {
    for (int k = 0; k < 3; ++k) {
      // One frame: points only (a line needs two, VTK logs an error otherwise).
      vtkPlot* line = chart->AddPlot(frames.size() > 1 ? vtkChart::LINE : vtkChart::POINTS);
      line->SetInputData(table, 0, k + 1);
      line->SetColor(colors[k][0], colors[k][1], colors[k][2], 255);
      line->SetWidth(2.0);
      if (auto* points = vtkPlotPoints::SafeDownCast(line)) points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    }
  }
  chart->SetTitle(title);
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  if (frames.empty()) {
    bottom->SetBehavior(vtkAxis::AUTO);
  } else {
    // Frames are integers: half a frame of margin, no sub-frame ticks around a single frame.
    const auto [lo, hi] =
        std::minmax_element(frames.begin(), frames.end(),
                            [](const FrameCounts& a, const FrameCounts& b) { return a.frame < b.frame; });
    bottom->SetBehavior(vtkAxis::FIXED);
    bottom->SetRange(lo->frame - 0.5, hi->frame + 0.5);
  }
  bottom->SetTitle(xTitle);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("");
  d_->description = title + "\n" + names[0] + ", " + names[1] + ", " + names[2] + " / " + xTitle;
  d_->size = frames.size();
}

namespace {

// A two-column table (x, y) whose y column carries the series name (the legend shows it).
vtkSmartPointer<vtkTable> xyTable(const std::vector<ObjectMapData::XY>& points, const std::string& name) {
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> x, y;
  x->SetName("x");
  y->SetName(name.c_str());
  table->AddColumn(x);
  table->AddColumn(y);
  table->SetNumberOfRows(static_cast<vtkIdType>(points.size()));
  for (size_t r = 0; r < points.size(); ++r) {
    table->SetValue(static_cast<vtkIdType>(r), 0, points[r][0]);
    table->SetValue(static_cast<vtkIdType>(r), 1, points[r][1]);
  }
  return table;
}

}  // namespace

void Chart::setObjectMap(const ObjectMapData& map, const ObjectMapTexts& texts) {
  vtkChartXY* chart = d_->xy;
  chart->ClearPlots();
  // The region first, so the objects are drawn over it: separate segments (PolyLine off joins pairs).
  if (!map.region.empty()) {
    std::vector<ObjectMapData::XY> ends;
    ends.reserve(map.region.size() * 2);
    for (const auto& s : map.region) {
      ends.push_back({s[0], s[1]});
      ends.push_back({s[2], s[3]});
    }
    vtkPlot* outline = chart->AddPlot(vtkChart::LINE);
    outline->SetInputData(xyTable(ends, texts.region), 0, 1);
    if (auto* line = vtkPlotLine::SafeDownCast(outline)) line->SetPolyLine(false);
    outline->SetColor(204, 121, 167, 255);
    outline->SetWidth(1.5);
  }
  const std::vector<ObjectMapData::XY>* series[3] = {&map.tp, &map.fn, &map.fp};
  for (int k = 0; k < 3; ++k) {
    if (series[k]->empty()) continue;  // VTK warns about empty inputs
    vtkPlot* plot = chart->AddPlot(vtkChart::POINTS);
    plot->SetInputData(xyTable(*series[k], texts.series[static_cast<size_t>(k)]), 0, 1);
    plot->SetColor(kOutcomeColors[k][0], kOutcomeColors[k][1], kOutcomeColors[k][2], 255);
    if (auto* points = vtkPlotPoints::SafeDownCast(plot)) {
      points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      points->SetMarkerSize(8);
    }
  }
  vtkPlot* sensor = chart->AddPlot(vtkChart::POINTS);
  sensor->SetInputData(xyTable({{0.0, 0.0}}, texts.sensor), 0, 1);
  sensor->SetColor(20, 20, 20, 255);
  if (auto* points = vtkPlotPoints::SafeDownCast(sensor)) {
    points->SetMarkerStyle(vtkPlotPoints::PLUS);
    points->SetMarkerSize(14);
  }
  chart->SetTitle(texts.title);
  d_->extent = map.extent > 0 ? map.extent : 10;
  d_->applyObjectMapRanges();
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(texts.xTitle);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(texts.yTitle);
  d_->description = texts.title + "\n" + texts.xTitle + " / " + texts.yTitle + "\n" + texts.series[0] + " " +
                    std::to_string(map.tp.size()) + ", " + texts.series[1] + " " +
                    std::to_string(map.fn.size()) + ", " + texts.series[2] + " " +
                    std::to_string(map.fp.size());
  if (!texts.region.empty()) d_->description += "\n" + texts.region;
  d_->objectCounts = {map.tp.size(), map.fn.size(), map.fp.size()};
  d_->regionSegments = map.region.size();
  d_->size = map.tp.size() + map.fn.size() + map.fp.size();
}

}  // namespace lb::render
