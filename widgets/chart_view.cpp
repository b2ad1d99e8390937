#include "chart_view.h"

#include "vtk_gl_bridge.h"

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <QContextMenuEvent>
#include <QCoreApplication>
#include <QDialog>
#include <QMenu>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "lidarbench/eval/evaluator.h"
#include "point_cloud_view.h"
#include "render/eval_plots.h"

namespace lb {

struct ChartView::Vtk {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
};

ChartView::ChartView(render::Chart::Kind kind, QWidget* parent)
    : QOpenGLWidget(parent), chart_(std::make_unique<render::Chart>(kind)), vtk_(std::make_unique<Vtk>()) {
  setFormat(PointCloudView::requiredFormat());
  setMinimumSize(320, 240);
  vtk_->window->SetOwnContext(false);
  vtk_->window->SetFrameBlitModeToBlitToCurrent();
  vtk_->window->SetMultiSamples(0);
  vtk_->window->SetReadyForRendering(false);
  vtk_->window->AddRenderer(chart_->renderer());
  bindVtkWindowToWidget(vtk_->window, this);
}

ChartView::~ChartView() {
  makeCurrent();
  cleanupGL();
  doneCurrent();
}

void ChartView::cleanupGL() {
  if (!glReady_) return;
  vtk_->window->Finalize();
  glReady_ = false;
}

void ChartView::initializeGL() {
  vtk_->window->SetOwnContext(false);
  vtk_->window->InitializeFromCurrentContext();
  glReady_ = true;
  connect(
      context(), &QOpenGLContext::aboutToBeDestroyed, this,
      [this] {
        makeCurrent();
        cleanupGL();
        doneCurrent();
      },
      Qt::DirectConnection);
}

void ChartView::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  vtk_->window->SetSize(static_cast<int>(w * dpr), static_cast<int>(h * dpr));
}

void ChartView::paintGL() {
  if (!glReady_) return;
  // A hidden tab (or grabFramebuffer on a hidden dock) paints without a resizeGL: follow the widget.
  const double dpr = devicePixelRatioF();
  vtk_->window->SetSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  chart_->setViewport(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  vtk_->window->SetReadyForRendering(true);
  vtk_->window->Render();
  if (chart_->equalizeAspect()) vtk_->window->Render();  // the object map keeps metres square
  vtk_->window->SetReadyForRendering(false);
  context()->functions()->glFinish();
}

void ChartView::mouseDoubleClickEvent(QMouseEvent* e) {
  e->accept();
  Q_EMIT openLargeRequested();
}

void ChartView::contextMenuEvent(QContextMenuEvent* e) {
  QMenu menu(this);
  menu.addAction(tr("Open in Window"), this, &ChartView::openLargeRequested);
  menu.exec(e->globalPos());
}

PlotsPanel::PlotsPanel(QWidget* parent)
    : QWidget(parent),
      tabs_(new QTabWidget),
      stageTimes_(new ChartView(render::Chart::Kind::StageTimes)),
      frameCounts_(new ChartView(render::Chart::Kind::FrameCounts)),
      objectMap_(new ChartView(render::Chart::Kind::ObjectMap)) {
  tabs_->addTab(stageTimes_, tr("Stage times"));
  tabs_->addTab(frameCounts_, tr("TP / FN / FP per frame"));
  tabs_->addTab(objectMap_, tr("Object map"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tabs_);
  for (ChartView* v : {stageTimes_, frameCounts_, objectMap_}) {
    const render::Chart::Kind kind = v->chart().kind();
    connect(v, &ChartView::openLargeRequested, this, [this, kind] { openLarge(kind); });
  }
  showEvaluation(nullptr, nullptr);
}

ChartView* PlotsPanel::openLarge(render::Chart::Kind kind) {
  auto* dialog = new QDialog(window());
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setObjectName(QStringLiteral("plotWindow"));
  const int index = kind == render::Chart::Kind::StageTimes    ? 0
                    : kind == render::Chart::Kind::FrameCounts ? 1
                                                               : 2;
  dialog->setWindowTitle(tabs_->tabText(index));
  auto* view = new ChartView(kind);
  auto* layout = new QVBoxLayout(dialog);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view);
  dialog->resize(960, 680);
  large_.push_back(view);
  showEvaluation(session_, plugin_);
  dialog->show();
  return view;
}

void PlotsPanel::showEvaluation(const Evaluator* session, const PluginInfo* plugin) {
  session_ = session;
  plugin_ = plugin;
  std::erase_if(large_, [](const QPointer<ChartView>& v) { return v.isNull(); });
  std::vector<ChartView*> views{stageTimes_, frameCounts_, objectMap_};
  for (const auto& v : large_) views.push_back(v);
  for (ChartView* v : views) {
    render::EvalCharts charts;  // only this view's chart
    switch (v->chart().kind()) {
      case render::Chart::Kind::StageTimes:
        charts.stageTimes = &v->chart();
        break;
      case render::Chart::Kind::FrameCounts:
        charts.frameCounts = &v->chart();
        break;
      case render::Chart::Kind::ObjectMap:
        charts.objectMap = &v->chart();
        break;
    }
    render::fillEvalCharts(session, plugin, charts);
    v->setDescription(QString::fromStdString(v->chart().description()));
    v->update();
  }
}

}  // namespace lb
