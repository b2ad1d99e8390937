#include "render/scene.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <limits>

#include "lidarbench/eval/object_matcher.h"
#include "render/view_aids.h"

namespace lb::render {

std::optional<ViewPreset> viewPresetFromName(std::string_view name) {
  if (name == "top") return ViewPreset::Top;
  if (name == "front") return ViewPreset::Front;
  if (name == "side") return ViewPreset::Side;
  if (name == "iso") return ViewPreset::Iso;
  return std::nullopt;
}

std::optional<std::array<double, 2>> CameraSnapshot::project(float x, float y, float z) const {
  const auto& m = viewProjection;
  const double cx = m[0] * x + m[1] * y + m[2] * z + m[3];
  const double cy = m[4] * x + m[5] * y + m[6] * z + m[7];
  const double cz = m[8] * x + m[9] * y + m[10] * z + m[11];
  const double cw = m[12] * x + m[13] * y + m[14] * z + m[15];
  if (cw <= 1e-12) return std::nullopt;
  const double nz = cz / cw;
  if (nz < -1.0 || nz > 1.0) return std::nullopt;
  return std::array<double, 2>{(cx / cw + 1.0) * 0.5 * width, (1.0 - (cy / cw + 1.0) * 0.5) * height};
}

namespace {

std::string trs(const std::string& text) {
  return QCoreApplication::translate("lb::render", text.c_str()).toStdString();
}

// A line/polygon polydata with per-cell colours, cleared and refilled for every frame.
struct ColoredGeometry {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedCharArray> colors;
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  bool polygons = false;

  explicit ColoredGeometry(bool asPolygons = false) : polygons(asPolygons) {
    colors->SetNumberOfComponents(3);
    colors->SetName("colors");
    poly->SetPoints(points);
    if (polygons)
      poly->SetPolys(cells);
    else
      poly->SetLines(cells);
    poly->GetCellData()->SetScalars(colors);
    mapper->SetInputData(poly);
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarModeToUseCellData();
    actor->SetMapper(mapper);
  }
  void clear() {
    points->Reset();
    cells->Reset();
    colors->Reset();
  }
  vtkIdType add(double x, double y, double z) { return points->InsertNextPoint(x, y, z); }
  void line(vtkIdType a, vtkIdType b, Rgb c) {
    const vtkIdType ids[2] = {a, b};
    cells->InsertNextCell(2, ids);
    colors->InsertNextTypedTuple(&c.r);
  }
  void cell(const std::vector<vtkIdType>& ids, Rgb c) {
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    colors->InsertNextTypedTuple(&c.r);
  }
  void commit() {
    points->Modified();
    cells->Modified();
    colors->Modified();
    poly->Modified();
    actor->SetVisibility(cells->GetNumberOfCells() > 0);
  }
};

Rgb classColor(const ClassTable& t, uint16_t id) {
  const ClassInfo* c = t.find(id);
  return c ? rgbOf(c->rgb()) : Rgb{255, 255, 255};
}

}  // namespace

struct Scene::Impl {
  ClassTable classes;
  SceneData data;
  std::string stage;
  ColorMode mode = ColorMode::Class;
  std::vector<uint16_t> errorClasses;
  std::vector<uint16_t> hiddenClasses;
  double pointSize = 2.0;
  double pixelRatio = 1.0;
  std::optional<Pose> sensorPose;
  std::vector<uint32_t> shown;  // empty = all points
  bool subsetActive = false;
  Legend legend;
  std::vector<bool> layers = std::vector<bool>(10, true);

  vtkNew<vtkRenderer> renderer;
  // Points: buffers kept across frames and resized in place.
  vtkNew<vtkPoints> cloudPoints;
  vtkNew<vtkFloatArray> cloudXyz;
  vtkNew<vtkUnsignedCharArray> cloudColors;
  // 32-bit vertex ids (half the memory of vtkIdType; a frame holds far fewer than 2^31 points).
  vtkNew<vtkTypeInt32Array> cloudConnectivity;
  vtkNew<vtkCellArray> cloudVerts;
  vtkNew<vtkTypeInt32Array> lodConnectivity;
  vtkNew<vtkCellArray> lodVerts;
  bool interacting = false;
  bool lodValid = false;
  size_t lodPoints = 250000;
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPolyDataMapper> cloudMapper;
  vtkNew<vtkActor> cloudActor;
  std::vector<uint8_t> rgb;

  ColoredGeometry boxes, truthBoxes, lines, origin, grid;
  ColoredGeometry planes{true};
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> captions;
  struct ImageActor {
    vtkNew<vtkPlaneSource> plane;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkImageData> image;
    vtkNew<vtkTexture> texture;
    vtkNew<vtkActor> actor;
  };
  std::vector<std::unique_ptr<ImageActor>> images;
  vtkNew<vtkLegendBoxActor> legendBox;
  vtkNew<vtkScalarBarActor> scalarBar;
  vtkNew<vtkLookupTable> ramp;
  vtkNew<vtkTextActor> title;
  vtkNew<vtkTextActor> legendTitle;  // what the colours mean ("Labels: class (ground truth)")
  vtkNew<vtkCallbackCommand> beforeRender;
  std::optional<uint32_t> highlighted;  // a labeled object's id, drawn bright with its caption
  bool autoBackground = false;
  bool liftDark = false;  // the class colours on screen went through liftedForDark
  size_t captionsUsed = 0;
  std::array<double, 6> gridBounds{0, -1, 0, -1, 0, -1};

  static void onBeforeRender(vtkObject*, unsigned long, void* self, void*) {
    auto* d = static_cast<Impl*>(self);
    std::vector<vtkBillboardTextActor3D*> shown;
    for (size_t i = 0; i < d->captionsUsed; ++i) {
      d->captions[i]->SetVisibility(true);  // decided again for this camera
      shown.push_back(d->captions[i]);
    }
    detail::declutterCaptions(d->renderer, shown, d->pixelRatio);
  }

  Impl() {
    renderer->SetBackground(0.08, 0.09, 0.11);
    renderer->SetBackgroundAlpha(1.0);  // opaque: Qt composites the widget's alpha
    cloudXyz->SetNumberOfComponents(3);
    cloudPoints->SetData(cloudXyz);
    cloudColors->SetNumberOfComponents(3);
    cloudColors->SetName("colors");
    cloud->SetPoints(cloudPoints);
    cloud->SetVerts(cloudVerts);
    cloud->GetPointData()->SetScalars(cloudColors);
    cloudMapper->SetInputData(cloud);
    cloudMapper->SetColorModeToDirectScalars();
    cloudMapper->SetScalarModeToUsePointData();
    cloudMapper->StaticOn();  // the input is modified in place, never through a pipeline update
    cloudActor->SetMapper(cloudMapper);
    cloudActor->GetProperty()->SetLighting(false);
    renderer->AddActor(cloudActor);

    for (ColoredGeometry* g : {&boxes, &truthBoxes, &lines, &origin, &grid}) {
      g->actor->GetProperty()->SetLighting(false);
      renderer->AddActor(g->actor);
    }
    applyPixelSizes();
    truthBoxes.actor->GetProperty()->SetOpacity(0.7);
    grid.actor->GetProperty()->SetOpacity(0.5);
    planes.actor->GetProperty()->SetOpacity(0.3);
    planes.actor->GetProperty()->SetLighting(false);
    renderer->AddActor(planes.actor);

    legendBox->SetPosition(0.80, 0.03);
    legendBox->SetPosition2(0.19, 0.30);
    legendBox->BorderOff();
    legendBox->SetPadding(2);
    legendBox->GetEntryTextProperty()->SetFontSize(14);
    legendBox->GetEntryTextProperty()->SetColor(0.95, 0.95, 0.95);
    legendBox->GetEntryTextProperty()->ShadowOff();
    legendBox->UseBackgroundOn();
    legendBox->SetBackgroundColor(0.0, 0.0, 0.0);
    legendBox->SetBackgroundOpacity(0.5);
    renderer->AddViewProp(legendBox);
    legendTitle->GetTextProperty()->SetFontSize(14);
    legendTitle->GetTextProperty()->BoldOn();
    legendTitle->GetTextProperty()->SetJustificationToRight();  // long titles grow into the view
    legendTitle->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
    legendTitle->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    renderer->AddViewProp(legendTitle);
    beforeRender->SetCallback(&Impl::onBeforeRender);
    beforeRender->SetClientData(this);
    renderer->AddObserver(vtkCommand::StartEvent, beforeRender);

    ramp->SetNumberOfTableValues(64);
    for (int i = 0; i < 64; ++i) {
      const Rgb c = rampColor(i / 63.0);
      ramp->SetTableValue(i, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
    }
    ramp->Build();
    scalarBar->SetLookupTable(ramp);
    scalarBar->SetNumberOfLabels(5);
    scalarBar->SetPosition(0.78, 0.05);
    scalarBar->SetPosition2(0.20, 0.40);
    scalarBar->SetBarRatio(0.2);
    scalarBar->SetTextPositionToPrecedeScalarBar();
    scalarBar->GetLabelTextProperty()->SetFontSize(12);
    scalarBar->GetTitleTextProperty()->SetFontSize(13);
    scalarBar->SetUnconstrainedFontSize(true);
    renderer->AddViewProp(scalarBar);

    title->GetTextProperty()->SetFontSize(14);
    title->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
    title->SetDisplayPosition(8, 8);
    renderer->AddViewProp(title);
  }

  bool on(Layer l) const { return layers[static_cast<size_t>(l)]; }

  void updatePoints(bool geometryChanged) {
    const Frame* f = data.frame.get();
    const size_t n = f ? f->size() : 0;
    if (geometryChanged) {
      cloudXyz->SetNumberOfTuples(static_cast<vtkIdType>(n));
      float* xyz = cloudXyz->GetPointer(0);
      for (size_t i = 0; i < n; ++i) {
        xyz[3 * i] = f->x[i];
        xyz[3 * i + 1] = f->y[i];
        xyz[3 * i + 2] = f->z[i];
      }
      cloudXyz->Modified();
      cloudPoints->Modified();
    }
    updateShown();
    updateColors();
    cloud->Modified();
  }

  void updateShown() {
    const Frame* f = data.frame.get();
    const size_t n = f ? f->size() : 0;
    shown.clear();
    subsetActive = false;
    if (!stage.empty() && data.result) {
      for (const StageOutput& s : data.result->stages) {
        if (s.id != stage) continue;
        if (!s.points.empty() || s.pointCount == 0) {
          subsetActive = true;
          for (uint32_t i : s.points)
            if (i < n) shown.push_back(i);
        }
        break;
      }
    }
    const bool hiding = !hiddenClasses.empty() && data.truth && data.truth->points.size() == n && n > 0;
    if (hiding) {
      std::vector<uint8_t> hidden(65536, 0);
      for (uint16_t c : hiddenClasses) hidden[c] = 1;
      const uint32_t* labels = data.truth->points.data();
      if (subsetActive) {
        std::erase_if(shown, [&](uint32_t i) { return hidden[labelClass(labels[i])] != 0; });
      } else {
        for (uint32_t i = 0; i < n; ++i)
          if (!hidden[labelClass(labels[i])]) shown.push_back(i);
        subsetActive = true;
      }
    }
    const size_t count = subsetActive ? shown.size() : n;
    cloudConnectivity->SetNumberOfValues(static_cast<vtkIdType>(count));
    int32_t* ids = cloudConnectivity->GetPointer(0);
    for (size_t i = 0; i < count; ++i) ids[i] = static_cast<int32_t>(subsetActive ? shown[i] : i);
    cloudVerts->SetData(1, cloudConnectivity);
    cloudVerts->Modified();
    lodValid = false;
    applyLod();
  }

  // Swaps the vertex cells between the full set and an even subsample while interacting.
  void applyLod() {
    const vtkIdType count = cloudConnectivity->GetNumberOfValues();
    const bool useLod = interacting && static_cast<size_t>(count) > lodPoints;
    if (useLod && !lodValid) {
      const vtkIdType stride =
          (count + static_cast<vtkIdType>(lodPoints) - 1) / static_cast<vtkIdType>(lodPoints);
      lodConnectivity->SetNumberOfValues((count + stride - 1) / stride);
      const int32_t* all = cloudConnectivity->GetPointer(0);
      int32_t* ids = lodConnectivity->GetPointer(0);
      for (vtkIdType i = 0, k = 0; i < count; i += stride) ids[k++] = all[i];
      lodVerts->SetData(1, lodConnectivity);
      lodVerts->Modified();
      lodValid = true;
    }
    vtkCellArray* wanted = useLod ? lodVerts.GetPointer() : cloudVerts.GetPointer();
    if (cloud->GetVerts() != wanted) {
      cloud->SetVerts(wanted);
      cloud->Modified();
    }
  }

  // VTK draws point sizes and line widths in device pixels: scale the logical sizes by the pixel ratio.
  void applyPixelSizes() {
    const auto px = [this](double logical) { return static_cast<float>(logical * pixelRatio); };
    cloudActor->GetProperty()->SetPointSize(px(pointSize));
    boxes.actor->GetProperty()->SetLineWidth(px(2.0));
    truthBoxes.actor->GetProperty()->SetLineWidth(px(1.0));
    lines.actor->GetProperty()->SetLineWidth(px(2.0));
    origin.actor->GetProperty()->SetLineWidth(px(3.0));
  }

  void updateColors() {
    const Frame* f = data.frame.get();
    const size_t n = f ? f->size() : 0;
    legend = Legend{};
    if (n > 0) {
      ColorInputs in;
      in.frame = f;
      if (data.truth && data.truth->points.size() == n) in.truth = data.truth->points;
      if (data.result && data.result->pointClass && data.result->pointClass->size() == n)
        in.predicted = *data.result->pointClass;
      in.classes = &classes;
      in.errorClasses = errorClasses;
      if (subsetActive) in.shown = shown;
      legend = computeColors(mode, in, rgb);
      liftDark = false;
      if (autoBackground && !legend.continuous && !detail::isLight(detail::readableBackground(legend))) {
        in.liftDark = liftDark = true;  // on the dark background, dark class colours are brightened
        legend = computeColors(mode, in, rgb);
      }
    } else {
      rgb.clear();
    }
    cloudColors->SetNumberOfTuples(static_cast<vtkIdType>(n));
    if (n) std::copy(rgb.begin(), rgb.end(), cloudColors->GetPointer(0));
    cloudColors->Modified();
    updateLegend();
  }

  void updateLegend() {
    const bool show = on(Layer::Legend) && data.frame && !data.frame->empty();
    scalarBar->SetVisibility(show && legend.continuous);
    legendBox->SetVisibility(show && !legend.continuous && !legend.entries.empty());
    legendTitle->SetVisibility(show && !legend.continuous && !legend.entries.empty());
    legendTitle->SetInput(trs(legend.title).c_str());
    if (autoBackground) applyBackground(detail::readableBackground(legend));
    if (legend.continuous) {
      ramp->SetRange(legend.min, legend.max);
      scalarBar->SetTitle(trs(legend.title).c_str());
      return;
    }
    std::vector<LegendEntry> entries;
    for (const LegendEntry& e : legend.entries)
      if (e.count > 0) entries.push_back(e);
    if (entries.size() > 12) entries.resize(12);
    legendBox->SetNumberOfEntries(static_cast<int>(entries.size()));
    for (size_t i = 0; i < entries.size(); ++i) {
      // The symbol carries the colour as cell scalars; the text stays in the (light) entry text colour
      // so dark classes remain legible.
      vtkNew<vtkPolyData> square;
      vtkNew<vtkPoints> p;
      p->InsertNextPoint(0, 0, 0);
      p->InsertNextPoint(1, 0, 0);
      p->InsertNextPoint(1, 1, 0);
      p->InsertNextPoint(0, 1, 0);
      vtkNew<vtkCellArray> c;
      const vtkIdType ids[4] = {0, 1, 2, 3};
      c->InsertNextCell(4, ids);
      vtkNew<vtkUnsignedCharArray> rgbCell;
      rgbCell->SetNumberOfComponents(3);
      rgbCell->InsertNextTypedTuple(&entries[i].color.r);
      square->SetPoints(p);
      square->SetPolys(c);
      square->GetCellData()->SetScalars(rgbCell);
      double noColor[3] = {-1, -1, -1};
      const std::string text = trs(entries[i].label) + "  " + std::to_string(entries[i].count);
      legendBox->SetEntry(static_cast<int>(i), square, text.c_str(), noColor);
    }
    const double height = std::min(0.02 + 0.03 * static_cast<double>(entries.size()), 0.45);
    legendBox->SetPosition2(0.19, height);
    legendTitle->GetPositionCoordinate()->SetValue(0.99, 0.035 + height);
  }

  void applyBackground(const std::array<double, 3>& bg) {
    renderer->SetBackground(bg[0], bg[1], bg[2]);
    const double text = detail::isLight(bg) ? 0.08 : 0.95;
    for (vtkTextProperty* p :
         {legendBox->GetEntryTextProperty(), legendTitle->GetTextProperty(), title->GetTextProperty(),
          scalarBar->GetLabelTextProperty(), scalarBar->GetTitleTextProperty()})
      p->SetColor(text, text, text);
    legendBox->SetBackgroundColor(1 - text, 1 - text, 1 - text);
  }

  static void addBox(ColoredGeometry& g, const Object& o, Rgb color) {
    const double cx = 0.5 * (o.min[0] + o.max[0]), cy = 0.5 * (o.min[1] + o.max[1]);
    const double yaw = o.yawDeg * M_PI / 180.0, c = std::cos(yaw), s = std::sin(yaw);
    vtkIdType id[8];
    for (int k = 0; k < 8; ++k) {
      const double x = (k & 1 ? o.max[0] : o.min[0]) - cx, y = (k & 2 ? o.max[1] : o.min[1]) - cy;
      const double z = k & 4 ? o.max[2] : o.min[2];
      id[k] = g.add(cx + c * x - s * y, cy + s * x + c * y, z);
    }
    static constexpr int edges[12][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}, {4, 5}, {5, 7},
                                         {7, 6}, {6, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (const auto& e : edges) g.line(id[e[0]], id[e[1]], color);
  }

  void updateBoxes() {
    boxes.clear();
    truthBoxes.clear();
    size_t captionCount = 0;
    const auto caption = [&](const Object& o, const std::string& text, Rgb color) {
      if (!on(Layer::Captions) || captionCount >= 200) return;
      if (captionCount == captions.size()) {
        captions.push_back(vtkSmartPointer<vtkBillboardTextActor3D>::New());
        captions.back()->GetTextProperty()->SetFontSize(13);
        captions.back()->GetTextProperty()->SetJustificationToCentered();
        renderer->AddActor(captions.back());
      }
      auto& a = captions[captionCount++];
      a->SetInput(text.c_str());
      a->SetPosition(0.5 * (o.min[0] + o.max[0]), 0.5 * (o.min[1] + o.max[1]), o.max[2] + 0.15);
      a->GetTextProperty()->SetColor(color.r / 255.0, color.g / 255.0, color.b / 255.0);
      a->SetVisibility(true);
    };
    // Errors mode: boxes show the object match (DESIGN section 10) — detections TP green / FP red, labeled
    // objects missed (FN) blue.
    std::vector<Rgb> detectionColor, truthColor;
    if (mode == ColorMode::Errors && data.result && data.truth) {
      const ObjectMatch m = matchObjects(data.truth->objects, data.result->objects);
      detectionColor.assign(data.result->objects.size(), outcomeColor(PointOutcome::Ignored));
      truthColor.assign(data.truth->objects.size(), outcomeColor(PointOutcome::TrueNegative));
      for (const ObjectMatch::Pair& p : m.matched)
        detectionColor[p.detection] = outcomeColor(PointOutcome::TruePositive);
      for (size_t i : m.wrong) detectionColor[i] = outcomeColor(PointOutcome::FalsePositive);
      for (size_t i : m.missed) truthColor[i] = outcomeColor(PointOutcome::FalseNegative);
    }
    if (highlighted && data.truth && on(Layer::TruthBoxes))
      for (const Object& o : data.truth->objects)
        if (o.id == *highlighted)
          caption(o, classes.nameOf(o.classId) + " #" + std::to_string(o.id), {255, 215, 0});
    if (data.result && on(Layer::Boxes)) {
      for (size_t k = 0; k < data.result->objects.size(); ++k) {
        const Object& o = data.result->objects[k];
        const Rgb color = detectionColor.empty() ? classColor(classes, o.classId) : detectionColor[k];
        addBox(boxes, o, color);
        std::string text = classes.nameOf(o.classId) + " #" + std::to_string(o.id);
        if (o.score < 1.0) text += " " + std::to_string(static_cast<int>(std::lround(o.score * 100))) + "%";
        caption(o, text, color);
      }
    }
    if (data.truth && on(Layer::TruthBoxes)) {
      for (size_t k = 0; k < data.truth->objects.size(); ++k) {
        const Object& o = data.truth->objects[k];
        if (highlighted && o.id == *highlighted) {
          addBox(boxes, o, Rgb{255, 215, 0});  // opaque and bright: the selected labeled object
          continue;
        }
        addBox(truthBoxes, o, truthColor.empty() ? Rgb{230, 230, 230} : truthColor[k]);
      }
    }
    for (size_t i = captionCount; i < captions.size(); ++i) captions[i]->SetVisibility(false);
    captionsUsed = captionCount;
    boxes.commit();
    truthBoxes.commit();
  }

  void updateOverlays() {
    lines.clear();
    planes.clear();
    if (data.result && on(Layer::Overlays)) {
      const Rgb lineColor{255, 220, 40};
      for (const SegmentOverlay& s : data.result->segments)
        lines.line(lines.add(s.from[0], s.from[1], s.from[2]), lines.add(s.to[0], s.to[1], s.to[2]),
                   lineColor);
      for (const PolylineOverlay& p : data.result->polylines) {
        vtkIdType prev = -1;
        for (const Vec3d& v : p.points) {
          const vtkIdType id = lines.add(v[0], v[1], v[2]);
          if (prev >= 0) lines.line(prev, id, lineColor);
          prev = id;
        }
      }
      for (const PlaneOverlay& pl : data.result->planes) {
        const double nn = std::sqrt(pl.a * pl.a + pl.b * pl.b + pl.c * pl.c);
        if (!(nn > 0)) continue;
        const double n[3] = {pl.a / nn, pl.b / nn, pl.c / nn};
        // Project the centre onto the plane, then span it with two tangents.
        const double dist = (n[0] * pl.center[0] + n[1] * pl.center[1] + n[2] * pl.center[2] + pl.d / nn);
        const double c[3] = {pl.center[0] - dist * n[0], pl.center[1] - dist * n[1],
                             pl.center[2] - dist * n[2]};
        double u[3] = {0, 0, 0};
        if (std::abs(n[2]) < 0.9)
          u[2] = 1;
        else
          u[0] = 1;
        double t1[3] = {n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
        const double l1 = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
        for (double& v : t1) v /= l1;
        const double t2[3] = {n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2],
                              n[0] * t1[1] - n[1] * t1[0]};
        const double e = pl.extent;
        std::vector<vtkIdType> ids;
        for (const auto& [a, b] : {std::pair{-1, -1}, std::pair{1, -1}, std::pair{1, 1}, std::pair{-1, 1}})
          ids.push_back(planes.add(c[0] + e * (a * t1[0] + b * t2[0]), c[1] + e * (a * t1[1] + b * t2[1]),
                                   c[2] + e * (a * t1[2] + b * t2[2])));
        planes.cell(ids, Rgb{120, 190, 255});
      }
    }
    lines.commit();
    planes.commit();
    updateImages();
  }

  void updateImages() {
    size_t used = 0;
    const Frame* f = data.frame.get();
    if (data.result && f && on(Layer::Images) && !stage.empty()) {
      double b[6];
      cloud->GetBounds(b);
      for (const ImageOverlay& im : data.result->images) {
        if (im.width <= 0 || im.height <= 0 || im.cells.size() != static_cast<size_t>(im.width) * im.height ||
            !(im.cellSize > 0))
          continue;
        if (used == images.size()) {
          images.push_back(std::make_unique<ImageActor>());
          auto& ia = *images.back();
          ia.mapper->SetInputConnection(ia.plane->GetOutputPort());
          ia.texture->SetInputData(ia.image);
          ia.texture->InterpolateOff();
          ia.actor->SetMapper(ia.mapper);
          ia.actor->SetTexture(ia.texture);
          ia.actor->GetProperty()->SetLighting(false);
          renderer->AddActor(ia.actor);
        }
        auto& ia = *images[used++];
        ia.image->SetDimensions(im.width, im.height, 1);
        ia.image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
        auto* px = static_cast<uint8_t*>(ia.image->GetScalarPointer());
        float maxValue = 0;
        for (float v : im.cells)
          if (std::isfinite(v)) maxValue = std::max(maxValue, v);
        for (size_t i = 0; i < im.cells.size(); ++i) {
          const float v = std::isfinite(im.cells[i]) ? im.cells[i] : 0.0f;
          const Rgb c = rampColor(maxValue > 0 ? v / maxValue : 0.0);
          px[4 * i] = c.r;
          px[4 * i + 1] = c.g;
          px[4 * i + 2] = c.b;
          px[4 * i + 3] = v > 0 ? 210 : 0;
        }
        ia.image->Modified();
        const double w = im.width * im.cellSize, h = im.height * im.cellSize;
        if (im.axes == "yz") {
          const double x = b[0] <= b[1] ? b[0] - 0.05 : 0.0;  // in front of the cloud (front view)
          ia.plane->SetOrigin(x, im.x0, im.y0);
          ia.plane->SetPoint1(x, im.x0 + w, im.y0);
          ia.plane->SetPoint2(x, im.x0, im.y0 + h);
        } else {
          const double z = b[4] <= b[5] ? b[5] + 0.05 : 0.0;  // above the cloud (top view)
          ia.plane->SetOrigin(im.x0, im.y0, z);
          ia.plane->SetPoint1(im.x0 + w, im.y0, z);
          ia.plane->SetPoint2(im.x0, im.y0 + h, z);
        }
        ia.actor->SetVisibility(true);
      }
    }
    for (size_t i = used; i < images.size(); ++i) images[i]->actor->SetVisibility(false);
  }

  void updateGrid() {
    double b[6];
    cloud->GetBounds(b);
    if (!(b[0] <= b[1])) b[0] = -5, b[1] = 5, b[2] = -5, b[3] = 5, b[4] = 0, b[5] = 0;
    if (std::equal(b, b + 6, gridBounds.begin())) return;
    std::copy(b, b + 6, gridBounds.begin());
    grid.clear();
    const double extent = std::max(b[1] - b[0], b[3] - b[2]);
    double spacing = 1.0;
    for (double s : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) {
      spacing = s;
      if (extent / s <= 60) break;
    }
    const double x0 = std::floor(b[0] / spacing) * spacing, x1 = std::ceil(b[1] / spacing) * spacing;
    const double y0 = std::floor(b[2] / spacing) * spacing, y1 = std::ceil(b[3] / spacing) * spacing;
    const double z = b[4];
    const Rgb c{90, 90, 100};
    for (double x = x0; x <= x1 + 1e-9; x += spacing) grid.line(grid.add(x, y0, z), grid.add(x, y1, z), c);
    for (double y = y0; y <= y1 + 1e-9; y += spacing) grid.line(grid.add(x0, y, z), grid.add(x1, y, z), c);
    grid.commit();
    grid.actor->SetVisibility(on(Layer::Grid) && grid.cells->GetNumberOfCells() > 0);
  }

  void updateOrigin() {
    origin.clear();
    const Frame* f = data.frame.get();
    Vec3d o{0, 0, 0};
    if (f) o = {-f->origin[0], -f->origin[1], -f->origin[2]};
    if (sensorPose) o = {sensorPose->x + o[0], sensorPose->y + o[1], sensorPose->z + o[2]};
    const bool meaningful = sensorPose.has_value() || !f || (f->origin == Vec3d{0, 0, 0});
    if (meaningful && on(Layer::Origin)) {
      double b[6];
      cloud->GetBounds(b);
      const double diag = b[0] <= b[1] ? std::hypot(b[1] - b[0], b[3] - b[2], b[5] - b[4]) : 10.0;
      const double len = std::max(0.5, 0.03 * diag);
      const vtkIdType c = origin.add(o[0], o[1], o[2]);
      origin.line(c, origin.add(o[0] + len, o[1], o[2]), Rgb{230, 50, 50});
      origin.line(c, origin.add(o[0], o[1] + len, o[2]), Rgb{50, 220, 50});
      origin.line(c, origin.add(o[0], o[1], o[2] + len), Rgb{60, 110, 255});
    }
    origin.commit();
  }

  void applyLayerVisibility() {
    cloudActor->SetVisibility(on(Layer::Points));
    grid.actor->SetVisibility(on(Layer::Grid) && grid.cells->GetNumberOfCells() > 0);
    title->SetVisibility(on(Layer::Title));
  }
};

Scene::Scene(const ClassTable& classes) : d_(std::make_unique<Impl>()) {
  d_->classes = classes;
  d_->updateGrid();
  d_->updateOrigin();
  setView(ViewPreset::Iso);
}

Scene::~Scene() = default;

vtkRenderer* Scene::renderer() const {
  return d_->renderer;
}

void Scene::setData(SceneData data) {
  const bool geometryChanged = data.frame != d_->data.frame;
  d_->data = std::move(data);
  d_->updatePoints(geometryChanged);
  d_->updateBoxes();
  d_->updateOverlays();
  if (geometryChanged) {
    d_->updateGrid();
    d_->updateOrigin();
  }
  d_->renderer->ResetCameraClippingRange();
}

void Scene::setHiddenClasses(std::vector<uint16_t> classes) {
  d_->hiddenClasses = std::move(classes);
  d_->updatePoints(false);
}

const std::vector<uint16_t>& Scene::hiddenClasses() const {
  return d_->hiddenClasses;
}

void Scene::labelsChanged(std::span<const uint32_t> changed) {
  const Frame* f = d_->data.frame.get();
  const size_t n = f ? f->size() : 0;
  const bool haveTruth = d_->data.truth && d_->data.truth->points.size() == n && n > 0;
  if (!changed.empty() && haveTruth && d_->hiddenClasses.empty() && d_->mode == ColorMode::Class &&
      static_cast<size_t>(d_->cloudColors->GetNumberOfTuples()) == n && d_->rgb.size() == 3 * n) {
    // A brush update: only the changed points get their new class colour.
    const uint32_t* labels = d_->data.truth->points.data();
    uint8_t* colors = d_->cloudColors->GetPointer(0);
    uint16_t lastClass = 0xFFFF;
    Rgb c;
    for (uint32_t i : changed) {
      if (i >= n) continue;
      const uint16_t cls = labelClass(labels[i]);
      if (cls != lastClass) {
        c = classColor(d_->classes, cls);
        if (d_->liftDark) c = liftedForDark(c);
        lastClass = cls;
      }
      for (uint8_t* out : {colors + 3 * size_t(i), d_->rgb.data() + 3 * size_t(i)}) {
        out[0] = c.r;
        out[1] = c.g;
        out[2] = c.b;
      }
    }
    d_->cloudColors->Modified();
    d_->cloud->Modified();
    return;
  }
  if (!changed.empty() && d_->hiddenClasses.empty() &&
      (d_->mode != ColorMode::Class && d_->mode != ColorMode::Errors))
    return;  // the colours do not depend on the labels
  d_->updatePoints(false);
  d_->updateBoxes();
}

const SceneData& Scene::data() const {
  return d_->data;
}

void Scene::setStage(const std::string& stageId) {
  if (stageId == d_->stage) return;
  d_->stage = stageId;
  d_->updatePoints(false);
  d_->updateImages();
}

const std::string& Scene::stage() const {
  return d_->stage;
}

void Scene::setColorMode(ColorMode mode) {
  if (mode == d_->mode) return;
  d_->mode = mode;
  d_->updateColors();
  d_->updateBoxes();
  d_->cloud->Modified();
}

ColorMode Scene::colorMode() const {
  return d_->mode;
}

void Scene::setErrorClasses(std::vector<uint16_t> classes) {
  d_->errorClasses = std::move(classes);
  d_->updateColors();
  d_->cloud->Modified();
}

void Scene::setPointSize(double pixels) {
  d_->pointSize = std::clamp(pixels, 1.0, 20.0);
  d_->applyPixelSizes();
}

void Scene::setPixelRatio(double ratio) {
  d_->pixelRatio = std::clamp(ratio, 0.25, 8.0);
  d_->applyPixelSizes();
}

double Scene::pixelRatio() const {
  return d_->pixelRatio;
}

double Scene::devicePointSize() const {
  return d_->pointSize * d_->pixelRatio;
}

double Scene::pointSize() const {
  return d_->pointSize;
}

void Scene::setLayerVisible(Layer layer, bool visible) {
  if (d_->layers[static_cast<size_t>(layer)] == visible) return;
  d_->layers[static_cast<size_t>(layer)] = visible;
  switch (layer) {
    case Layer::Boxes:
    case Layer::TruthBoxes:
    case Layer::Captions:
      d_->updateBoxes();
      break;
    case Layer::Overlays:
      d_->updateOverlays();
      break;
    case Layer::Images:
      d_->updateImages();
      break;
    case Layer::Origin:
      d_->updateOrigin();
      break;
    case Layer::Legend:
      d_->updateLegend();
      break;
    default:
      d_->applyLayerVisibility();
      break;
  }
}

bool Scene::layerVisible(Layer layer) const {
  return d_->on(layer);
}

void Scene::setSensorPose(std::optional<Pose> pose) {
  d_->sensorPose = pose;
  d_->updateOrigin();
}

void Scene::setTitle(const std::string& text) {
  d_->title->SetInput(text.c_str());
}

void Scene::setClassTable(const ClassTable& classes) {
  d_->classes = classes;
  d_->updateColors();
  d_->updateBoxes();
}

void Scene::setBackground(double r, double g, double b) {
  d_->autoBackground = false;
  d_->applyBackground({r, g, b});
}

void Scene::setAutoBackground(bool on) {
  d_->autoBackground = on;
  d_->updateLegend();
}

std::array<double, 3> Scene::background() const {
  std::array<double, 3> bg{};
  d_->renderer->GetBackground(bg.data());
  return bg;
}

void Scene::setHighlightedObject(std::optional<uint32_t> id) {
  if (id == d_->highlighted) return;
  d_->highlighted = id;
  d_->updateBoxes();
}

std::optional<uint32_t> Scene::highlightedObject() const {
  return d_->highlighted;
}

std::string Scene::legendTitle() const {
  return d_->legendTitle->GetVisibility() ? std::string(d_->legendTitle->GetInput()) : std::string();
}

size_t Scene::visibleCaptionCount() const {
  size_t n = 0;
  for (const auto& c : d_->captions) n += c->GetVisibility() ? 1 : 0;
  return n;
}

void Scene::frameData(ViewPreset view, double aspect) {
  setView(view);
  if (!d_->data.frame || d_->data.frame->empty()) return;
  const std::array<double, 6> b = detail::robustBounds(
      *d_->data.frame, d_->subsetActive ? std::span<const uint32_t>(d_->shown) : std::span<const uint32_t>{});
  detail::fitCameraToBox(d_->renderer->GetActiveCamera(), b, aspect);
  d_->renderer->ResetCameraClippingRange(d_->cloud->GetBounds());
}

void Scene::setView(ViewPreset view) {
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  double b[6];
  d_->cloud->GetBounds(b);
  if (!(b[0] <= b[1])) b[0] = -1, b[1] = 1, b[2] = -1, b[3] = 1, b[4] = -1, b[5] = 1;
  const double c[3] = {0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])};
  double dir[3] = {-1, -1, 0.8}, up[3] = {0, 0, 1};
  switch (view) {
    case ViewPreset::Top:
      dir[0] = 0, dir[1] = 0, dir[2] = 1, up[0] = 0, up[1] = 1, up[2] = 0;
      break;
    case ViewPreset::Front:
      dir[0] = -1, dir[1] = 0, dir[2] = 0;
      break;
    case ViewPreset::Side:
      dir[0] = 0, dir[1] = -1, dir[2] = 0;
      break;
    case ViewPreset::Iso:
      break;
  }
  cam->SetFocalPoint(c);
  cam->SetPosition(c[0] + dir[0], c[1] + dir[1], c[2] + dir[2]);
  cam->SetViewUp(up);
  cam->SetViewAngle(30);
  d_->renderer->ResetCamera(b);
  d_->renderer->ResetCameraClippingRange();
}

void Scene::resetCamera() {
  setView(ViewPreset::Iso);
}

void Scene::focusOn(const Vec3f& p) {
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  double fp[3], pos[3];
  cam->GetFocalPoint(fp);
  cam->GetPosition(pos);
  const double shift[3] = {p[0] - fp[0], p[1] - fp[1], p[2] - fp[2]};
  cam->SetFocalPoint(p[0], p[1], p[2]);
  cam->SetPosition(pos[0] + shift[0], pos[1] + shift[1], pos[2] + shift[2]);
  d_->renderer->ResetCameraClippingRange();
}

CameraSnapshot Scene::camera(int width, int height) const {
  CameraSnapshot snap;
  snap.width = width;
  snap.height = height;
  const double aspect = height > 0 ? static_cast<double>(width) / height : 1.0;
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) snap.viewProjection[static_cast<size_t>(4 * r + c)] = m->GetElement(r, c);
  vtkMatrix4x4* v = cam->GetModelViewTransformMatrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) snap.view[static_cast<size_t>(4 * r + c)] = v->GetElement(r, c);
  vtkMatrix4x4* p = cam->GetProjectionTransformMatrix(aspect, -1, 1);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) snap.projection[static_cast<size_t>(4 * r + c)] = p->GetElement(r, c);
  return snap;
}

CameraState Scene::cameraState() const {
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  CameraState st;
  cam->GetPosition(st.position.data());
  cam->GetFocalPoint(st.focalPoint.data());
  cam->GetViewUp(st.viewUp.data());
  st.viewAngle = cam->GetViewAngle();
  return st;
}

void Scene::setCameraState(const CameraState& st) {
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  cam->SetPosition(st.position.data());
  cam->SetFocalPoint(st.focalPoint.data());
  cam->SetViewUp(st.viewUp.data());
  cam->SetViewAngle(std::clamp(st.viewAngle, 1.0, 120.0));
  cam->OrthogonalizeViewUp();
  d_->renderer->ResetCameraClippingRange();
}

void Scene::azimuth(double degrees) {
  d_->renderer->GetActiveCamera()->Azimuth(degrees);
  d_->renderer->ResetCameraClippingRange();
}

std::optional<uint32_t> Scene::pickPoint(double x, double y, int width, int height, double radiusPx) const {
  const Frame* f = d_->data.frame.get();
  if (!f || f->empty()) return std::nullopt;
  const CameraSnapshot cam = camera(width, height);
  std::optional<uint32_t> best;
  double bestD2 = radiusPx * radiusPx;
  const auto test = [&](uint32_t i) {
    const auto p = cam.project(f->x[i], f->y[i], f->z[i]);
    if (!p) return;
    const double d2 = ((*p)[0] - x) * ((*p)[0] - x) + ((*p)[1] - y) * ((*p)[1] - y);
    if (d2 <= bestD2) bestD2 = d2, best = i;
  };
  if (d_->subsetActive) {
    for (uint32_t i : d_->shown) test(i);
  } else {
    for (size_t i = 0; i < f->size(); ++i) test(static_cast<uint32_t>(i));
  }
  return best;
}

std::vector<uint32_t> Scene::shownPoints() const {
  if (d_->subsetActive) return d_->shown;
  std::vector<uint32_t> all(d_->data.frame ? d_->data.frame->size() : 0);
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<uint32_t>(i);
  return all;
}

size_t Scene::shownPointCount() const {
  return d_->subsetActive ? d_->shown.size() : (d_->data.frame ? d_->data.frame->size() : 0);
}

const Legend& Scene::legend() const {
  return d_->legend;
}

void Scene::setInteracting(bool interacting) {
  if (d_->interacting == interacting) return;
  d_->interacting = interacting;
  d_->applyLod();
}

bool Scene::interacting() const {
  return d_->interacting;
}

void Scene::setLodPoints(size_t points) {
  d_->lodPoints = std::max<size_t>(points, 1000);
  d_->lodValid = false;
  d_->applyLod();
}

}  // namespace lb::render
