#pragma once
// The Tune dock's chart (render::TuneChart) in a QOpenGLWidget, integrated like the Plots dock's
// ChartView (vtkGenericOpenGLRenderWindow on the widget's context). A left click reports the data
// coordinates under the mouse, so the dock can apply the point or heat-map cell there.
#include <QOpenGLWidget>
#include <QPoint>
#include <array>
#include <memory>
#include <optional>

#include "render/tune_chart.h"

namespace lb {

class TunePlotView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit TunePlotView(QWidget* parent = nullptr);
  ~TunePlotView() override;
  render::TuneChart& chart() { return chart_; }
  bool glReady() const { return glReady_; }
  // The widget position (logical pixels) of data coordinates, after a paint; nullopt before.
  std::optional<QPoint> positionOf(double x, double y) const;

 Q_SIGNALS:
  void clicked(double x, double y);  // data coordinates inside the plot area

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  struct Vtk;
  void cleanupGL();
  render::TuneChart chart_;
  std::unique_ptr<Vtk> vtk_;
  bool glReady_ = false;
};

}  // namespace lb
