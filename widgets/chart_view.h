#pragma once
// A VTK chart (render::Chart) in a QOpenGLWidget, with the same vtkGenericOpenGLRenderWindow integration as
// the 3D view (DESIGN section 11), and the plots dock: stage-time box plots, TP / FN / FP per frame
// and the object map (object results in sensor coordinates with the active-channel region).
#include <QOpenGLWidget>
#include <QPointer>
#include <QWidget>
#include <memory>
#include <vector>

#include "render/charts.h"

class QTabWidget;

namespace lb {

class Evaluator;
struct PluginInfo;

class ChartView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit ChartView(render::Chart::Kind kind, QWidget* parent = nullptr);
  ~ChartView() override;
  render::Chart& chart() { return *chart_; }
  bool glReady() const { return glReady_; }
  // What the plot shows, as text (the tooltip): axes and, for the box plot, each stage's numbers.
  void setDescription(const QString& text) { setToolTip(text); }

 Q_SIGNALS:
  void openLargeRequested();  // double-click or "Open in Window"

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void contextMenuEvent(QContextMenuEvent* e) override;

 private:
  struct Vtk;
  void cleanupGL();
  std::unique_ptr<render::Chart> chart_;
  std::unique_ptr<Vtk> vtk_;
  bool glReady_ = false;
};

class PlotsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlotsPanel(QWidget* parent = nullptr);
  // Re-plots from the session's evaluation (null = empty plots). `plugin` labels the stages.
  void showEvaluation(const Evaluator* session, const PluginInfo* plugin);
  ChartView* stageTimes() const { return stageTimes_; }
  ChartView* frameCounts() const { return frameCounts_; }
  ChartView* objectMap() const { return objectMap_; }
  QTabWidget* tabs() const { return tabs_; }
  // Opens the plot of `kind` in its own resizable window (filled like the dock's, kept up to date).
  ChartView* openLarge(render::Chart::Kind kind);

 private:
  QTabWidget* tabs_;
  std::vector<QPointer<ChartView>> large_;
  const Evaluator* session_ = nullptr;
  const PluginInfo* plugin_ = nullptr;
  ChartView* stageTimes_;
  ChartView* frameCounts_;
  ChartView* objectMap_;
};

}  // namespace lb
