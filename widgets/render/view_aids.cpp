#include "render/view_aids.h"

#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace lb::render::detail {

namespace {
constexpr std::array<double, 3> kDark{0.08, 0.09, 0.11};
constexpr std::array<double, 3> kLight{0.90, 0.91, 0.93};

double channel(double c) {
  return c <= 0.03928 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double luminance(double r, double g, double b) {
  return 0.2126 * channel(r) + 0.7152 * channel(g) + 0.0722 * channel(b);
}
double contrast(double a, double b) {
  return (std::max(a, b) + 0.05) / (std::min(a, b) + 0.05);
}
}  // namespace

std::array<double, 6> robustBounds(const Frame& f, std::span<const uint32_t> shown) {
  const size_t n = shown.empty() ? f.size() : shown.size();
  if (n == 0) return {0, -1, 0, -1, 0, -1};
  const size_t stride = std::max<size_t>(1, n / 20000);
  std::array<std::vector<float>, 3> v;
  for (size_t k = 0; k < n; k += stride) {
    const size_t i = shown.empty() ? k : shown[k];
    v[0].push_back(f.x[i]), v[1].push_back(f.y[i]), v[2].push_back(f.z[i]);
  }
  std::array<double, 6> b{};
  for (size_t a = 0; a < 3; ++a) {
    auto& c = v[a];
    const size_t lo = c.size() / 100, hi = c.size() - 1 - c.size() / 100;
    std::nth_element(c.begin(), c.begin() + static_cast<ptrdiff_t>(lo), c.end());
    b[2 * a] = c[lo];
    std::nth_element(c.begin(), c.begin() + static_cast<ptrdiff_t>(hi), c.end());
    b[2 * a + 1] = c[hi];
    if (b[2 * a + 1] - b[2 * a] < 1e-3) b[2 * a] -= 0.5, b[2 * a + 1] += 0.5;
  }
  return b;
}

void fitCameraToBox(vtkCamera* cam, const std::array<double, 6>& b, double aspect, double fill) {
  if (!(b[0] <= b[1]) || aspect <= 0) return;
  const double c[3] = {0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])};
  double pos[3], fp[3];
  cam->GetPosition(pos);
  cam->GetFocalPoint(fp);
  // Aim at the box centre, keeping the direction.
  cam->SetFocalPoint(c);
  cam->SetPosition(c[0] + pos[0] - fp[0], c[1] + pos[1] - fp[1], c[2] + pos[2] - fp[2]);
  // A few fixed-point steps: the projected extent scales about linearly with the distance.
  for (int iteration = 0; iteration < 4; ++iteration) {
    vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
    double extent = 0;
    for (int k = 0; k < 8; ++k) {
      const double p[4] = {b[k & 1 ? 1 : 0], b[k & 2 ? 3 : 2], b[k & 4 ? 5 : 4], 1};
      double out[4];
      m->MultiplyPoint(p, out);
      if (out[3] <= 1e-9) continue;
      extent = std::max({extent, std::abs(out[0] / out[3]), std::abs(out[1] / out[3])});
    }
    if (extent <= 0) return;
    const double factor = extent / fill;
    if (std::abs(factor - 1) < 0.02) return;
    cam->Dolly(1.0 / factor);
  }
}

std::array<double, 3> readableBackground(const Legend& legend) {
  if (legend.continuous || legend.entries.empty()) return kDark;
  const double dark = luminance(kDark[0], kDark[1], kDark[2]);
  const double light = luminance(kLight[0], kLight[1], kLight[2]);
  // The worst-contrast colour decides, weighted towards colours covering many points.
  int64_t total = 0;
  for (const LegendEntry& e : legend.entries) total += e.count;
  double worstDark = 1e9, worstLight = 1e9;
  for (const LegendEntry& e : legend.entries) {
    if (e.count * 200 < total) continue;  // under half a percent of the points
    const double l = luminance(e.color.r / 255.0, e.color.g / 255.0, e.color.b / 255.0);
    worstDark = std::min(worstDark, contrast(l, dark));
    worstLight = std::min(worstLight, contrast(l, light));
  }
  return worstLight > worstDark * 1.15 ? kLight : kDark;
}

bool isLight(const std::array<double, 3>& bg) {
  return luminance(bg[0], bg[1], bg[2]) > 0.4;
}

void declutterCaptions(vtkRenderer* renderer, std::span<vtkBillboardTextActor3D* const> captions,
                       double pixelRatio) {
  struct Rect {
    double x0, y0, x1, y1;
  };
  std::vector<Rect> kept;
  for (vtkBillboardTextActor3D* a : captions) {
    if (!a->GetVisibility()) continue;
    double p[3];
    a->GetPosition(p);
    renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
    renderer->WorldToDisplay();
    double d[3];
    renderer->GetDisplayPoint(d);
    const char* text = a->GetInput();
    const double w = 0.62 * a->GetTextProperty()->GetFontSize() * pixelRatio *
                     static_cast<double>(text ? std::strlen(text) : 0);
    const double h = 1.3 * a->GetTextProperty()->GetFontSize() * pixelRatio;
    const Rect r{d[0] - w / 2, d[1] - h / 2, d[0] + w / 2, d[1] + h / 2};
    const bool overlaps = std::any_of(kept.begin(), kept.end(), [&](const Rect& k) {
      return r.x0 < k.x1 && k.x0 < r.x1 && r.y0 < k.y1 && k.y0 < r.y1;
    });
    if (overlaps || d[2] < 0 || d[2] > 1)
      a->SetVisibility(false);
    else
      kept.push_back(r);
  }
}

}  // namespace lb::render::detail
