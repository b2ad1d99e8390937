#include "render/tune_chart.h"

#include <vtkAxis.h>
#include <vtkChartHistogram2D.h>
#include <vtkChartXY.h>
#include <vtkColorTransferFunction.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lb::render {

namespace {
// Okabe-Ito blue for the curve, vermillion for the best point.
constexpr unsigned char kCurve[3] = {0, 114, 178};
constexpr unsigned char kBest[3] = {213, 94, 0};
// Viridis at five stops: readable in grey and for colour-blind users.
constexpr double kViridis[5][3] = {{0.267, 0.005, 0.329},
                                   {0.229, 0.322, 0.546},
                                   {0.128, 0.567, 0.551},
                                   {0.369, 0.789, 0.383},
                                   {0.993, 0.906, 0.144}};

void setTicks(vtkAxis* axis, const std::vector<std::string>& labels) {
  vtkNew<vtkDoubleArray> positions;
  vtkNew<vtkStringArray> names;
  for (size_t i = 0; i < labels.size(); ++i) {
    positions->InsertNextValue(static_cast<double>(i));
    names->InsertNextValue(labels[i]);
  }
  axis->SetCustomTickPositions(positions, names);
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetRange(-0.5, static_cast<double>(labels.size()) - 0.5);
}

void clearTicks(vtkAxis* axis) {
  axis->SetCustomTickPositions(nullptr, nullptr);
  axis->SetBehavior(vtkAxis::AUTO);
}
}  // namespace

struct TuneChart::Impl {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkContextActor> actor;
  vtkNew<vtkChartXY> curve;
  vtkNew<vtkChartHistogram2D> heat;
  vtkNew<vtkImageData> image;
  vtkNew<vtkColorTransferFunction> colors;
  bool heatMap = false;
  size_t size = 0;

  Impl() {
    renderer->SetBackground(1.0, 1.0, 1.0);
    renderer->AddActor(actor);
    actor->GetScene()->SetRenderer(renderer);
    actor->GetScene()->AddItem(curve);
    for (vtkChart* c :
         {static_cast<vtkChart*>(curve.GetPointer()), static_cast<vtkChart*>(heat.GetPointer())}) {
      c->GetTitleProperties()->SetFontSize(15);
      c->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
    }
    curve->SetShowLegend(false);  // one series: the title names it, the best point is the diamond
    heat->SetShowLegend(true);
    colors->SetNanColor(0.82, 0.82, 0.82);
  }

  vtkChartXY* active() const {
    return heatMap ? static_cast<vtkChartXY*>(heat.GetPointer()) : curve.GetPointer();
  }

  void show(bool asHeatMap) {
    if (asHeatMap == heatMap) return;
    actor->GetScene()->ClearItems();
    actor->GetScene()->AddItem(asHeatMap ? static_cast<vtkChart*>(heat.GetPointer()) : curve.GetPointer());
    heatMap = asHeatMap;
  }
};

TuneChart::TuneChart() : d_(std::make_unique<Impl>()) {}
TuneChart::~TuneChart() = default;

vtkRenderer* TuneChart::renderer() const {
  return d_->renderer;
}
bool TuneChart::heatMap() const {
  return d_->heatMap;
}
size_t TuneChart::size() const {
  return d_->size;
}

void TuneChart::setCurve(std::vector<TuneCurvePoint> points, const TuneChartTexts& texts,
                         const std::vector<std::string>& xLabels) {
  d_->show(false);
  vtkChartXY* chart = d_->curve;
  chart->ClearPlots();
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
  const auto table = [](const std::vector<TuneCurvePoint>& pts, const std::string& xName,
                        const std::string& yName) {
    auto t = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> x, y;
    x->SetName(xName.c_str());
    y->SetName(yName.c_str());
    t->AddColumn(x);
    t->AddColumn(y);
    t->SetNumberOfRows(static_cast<vtkIdType>(pts.size()));
    for (size_t r = 0; r < pts.size(); ++r) {
      t->SetValue(static_cast<vtkIdType>(r), 0, pts[r].x);
      t->SetValue(static_cast<vtkIdType>(r), 1, pts[r].y);
    }
    return t;
  };
  if (!points.empty()) {
    auto all = table(points, texts.xTitle, texts.seriesName);
    // One point: a marker only (a line needs two, VTK logs an error otherwise).
    vtkPlot* line = chart->AddPlot(points.size() > 1 ? vtkChart::LINE : vtkChart::POINTS);
    line->SetInputData(all, 0, 1);
    line->SetColor(kCurve[0], kCurve[1], kCurve[2], 255);
    line->SetWidth(2.0);
    if (auto* p = vtkPlotPoints::SafeDownCast(line)) {
      p->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      p->SetMarkerSize(9);
    }
    std::vector<TuneCurvePoint> best;
    std::copy_if(points.begin(), points.end(), std::back_inserter(best),
                 [](const auto& p) { return p.best; });
    if (!best.empty()) {
      vtkPlot* marker = chart->AddPlot(vtkChart::POINTS);
      marker->SetInputData(table(best, texts.xTitle, texts.bestName), 0, 1);
      marker->SetColor(kBest[0], kBest[1], kBest[2], 255);
      if (auto* p = vtkPlotPoints::SafeDownCast(marker)) {
        p->SetMarkerStyle(vtkPlotPoints::DIAMOND);
        p->SetMarkerSize(16);
      }
    }
  }
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  if (!xLabels.empty()) {
    setTicks(bottom, xLabels);
  } else {
    clearTicks(bottom);
    if (!points.empty()) {
      // A margin of 5 % of the span (or ±0.5 around a single value) keeps the end points off the frame.
      const double lo = points.front().x, hi = points.back().x;
      const double margin = hi > lo ? 0.05 * (hi - lo) : 0.5;
      bottom->SetBehavior(vtkAxis::FIXED);
      bottom->SetRange(lo - margin, hi + margin);
    }
  }
  bottom->SetTitle(texts.xTitle);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  if (points.empty()) {
    left->SetBehavior(vtkAxis::AUTO);
  } else {
    // Markers at the extremes stay inside the frame: 8 % of the span above and below.
    const auto [lo, hi] = std::minmax_element(points.begin(), points.end(),
                                              [](const auto& a, const auto& b) { return a.y < b.y; });
    const double margin = hi->y > lo->y ? 0.08 * (hi->y - lo->y) : std::max(0.05, std::abs(hi->y) * 0.1);
    left->SetBehavior(vtkAxis::FIXED);
    left->SetRange(lo->y - margin, hi->y + margin);
  }
  left->SetTitle(texts.yTitle);
  chart->SetTitle(texts.title);
  d_->size = points.size();
}

void TuneChart::setHeatMap(const std::vector<double>& values, const std::vector<std::string>& xLabels,
                           const std::vector<std::string>& yLabels, const TuneChartTexts& texts) {
  d_->show(true);
  const int nx = std::max<int>(1, static_cast<int>(xLabels.size()));
  const int ny = std::max<int>(1, static_cast<int>(yLabels.size()));
  vtkImageData* image = d_->image;
  image->SetDimensions(nx, ny, 1);
  image->SetOrigin(-0.5, -0.5, 0);
  image->SetSpacing(1, 1, 1);
  image->AllocateScalars(VTK_DOUBLE, 1);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  size_t filled = 0;
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const size_t i = static_cast<size_t>(iy) * static_cast<size_t>(nx) + static_cast<size_t>(ix);
      const double v = i < values.size() ? values[i] : std::numeric_limits<double>::quiet_NaN();
      *static_cast<double*>(image->GetScalarPointer(ix, iy, 0)) = v;
      if (std::isnan(v)) continue;
      lo = std::min(lo, v), hi = std::max(hi, v);
      ++filled;
    }
  image->Modified();
  if (filled == 0) lo = 0, hi = 1;
  if (hi <= lo) hi = lo + 1e-9;
  d_->colors->RemoveAllPoints();
  for (int k = 0; k < 5; ++k)
    d_->colors->AddRGBPoint(lo + (hi - lo) * k / 4.0, kViridis[k][0], kViridis[k][1], kViridis[k][2]);
  vtkChartHistogram2D* chart = d_->heat;
  chart->SetInputData(image);
  chart->SetTransferFunction(d_->colors);
  setTicks(chart->GetAxis(vtkAxis::BOTTOM), xLabels);
  setTicks(chart->GetAxis(vtkAxis::LEFT), yLabels);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(texts.xTitle);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(texts.yTitle);
  chart->SetTitle(texts.title);
  d_->size = filled;
}

std::optional<std::array<double, 2>> TuneChart::toData(double px, double py) const {
  vtkChartXY* chart = d_->active();
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  const vtkVector2f x1 = bottom->GetPosition1(), x2 = bottom->GetPosition2();
  const vtkVector2f y1 = left->GetPosition1(), y2 = left->GetPosition2();
  if (x2.GetX() <= x1.GetX() || y2.GetY() <= y1.GetY()) return std::nullopt;  // not drawn yet
  if (px < x1.GetX() || px > x2.GetX() || py < y1.GetY() || py > y2.GetY()) return std::nullopt;
  const double fx = (px - x1.GetX()) / (x2.GetX() - x1.GetX());
  const double fy = (py - y1.GetY()) / (y2.GetY() - y1.GetY());
  return std::array<double, 2>{bottom->GetMinimum() + fx * (bottom->GetMaximum() - bottom->GetMinimum()),
                               left->GetMinimum() + fy * (left->GetMaximum() - left->GetMinimum())};
}

std::optional<std::array<double, 2>> TuneChart::toPixel(double x, double y) const {
  vtkChartXY* chart = d_->active();
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  const vtkVector2f x1 = bottom->GetPosition1(), x2 = bottom->GetPosition2();
  const vtkVector2f y1 = left->GetPosition1(), y2 = left->GetPosition2();
  const double sx = bottom->GetMaximum() - bottom->GetMinimum(), sy = left->GetMaximum() - left->GetMinimum();
  if (x2.GetX() <= x1.GetX() || y2.GetY() <= y1.GetY() || sx <= 0 || sy <= 0) return std::nullopt;
  return std::array<double, 2>{x1.GetX() + (x - bottom->GetMinimum()) / sx * (x2.GetX() - x1.GetX()),
                               y1.GetY() + (y - left->GetMinimum()) / sy * (y2.GetY() - y1.GetY())};
}

}  // namespace lb::render
