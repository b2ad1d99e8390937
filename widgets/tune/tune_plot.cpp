#include "tune/tune_plot.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <cmath>

#include "point_cloud_view.h"
#include "vtk_gl_bridge.h"

namespace lb {

struct TunePlotView::Vtk {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
};

TunePlotView::TunePlotView(QWidget* parent) : QOpenGLWidget(parent), vtk_(std::make_unique<Vtk>()) {
  setFormat(PointCloudView::requiredFormat());
  setMinimumSize(280, 220);
  vtk_->window->SetOwnContext(false);
  vtk_->window->SetFrameBlitModeToBlitToCurrent();
  vtk_->window->SetMultiSamples(0);
  vtk_->window->SetReadyForRendering(false);
  vtk_->window->AddRenderer(chart_.renderer());
  bindVtkWindowToWidget(vtk_->window, this);
}

TunePlotView::~TunePlotView() {
  makeCurrent();
  cleanupGL();
  doneCurrent();
}

void TunePlotView::cleanupGL() {
  if (!glReady_) return;
  vtk_->window->Finalize();
  glReady_ = false;
}

void TunePlotView::initializeGL() {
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

void TunePlotView::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  vtk_->window->SetSize(static_cast<int>(w * dpr), static_cast<int>(h * dpr));
}

void TunePlotView::paintGL() {
  if (!glReady_) return;
  const double dpr = devicePixelRatioF();
  vtk_->window->SetSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  vtk_->window->SetReadyForRendering(true);
  vtk_->window->Render();
  vtk_->window->SetReadyForRendering(false);
  context()->functions()->glFinish();
}

std::optional<QPoint> TunePlotView::positionOf(double x, double y) const {
  const auto px = chart_.toPixel(x, y);
  if (!px) return std::nullopt;
  const double dpr = devicePixelRatioF();
  return QPoint(static_cast<int>(std::lround((*px)[0] / dpr)),
                static_cast<int>(std::lround(height() - (*px)[1] / dpr)));
}

void TunePlotView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QOpenGLWidget::mousePressEvent(event);
  // VTK's scene has its origin at the bottom left, in device pixels.
  const double dpr = devicePixelRatioF();
  const QPointF p = event->position();
  if (const auto data = chart_.toData(p.x() * dpr, (height() - p.y()) * dpr)) {
    Q_EMIT clicked((*data)[0], (*data)[1]);
    event->accept();
    return;
  }
  QOpenGLWidget::mousePressEvent(event);
}

}  // namespace lb
