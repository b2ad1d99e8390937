#pragma once
// Readability aids of the 3D view, kept apart from the scene's actors: framing that ignores stray
// points, a background on which the class colours on screen read best, and captions that do not
// overlap. Internal to lidarbench_render (VTK types appear here, not in scene.h).
#include <array>
#include <span>
#include <vector>

#include "lidarbench/frame.h"
#include "render/point_colors.h"

class vtkBillboardTextActor3D;
class vtkCamera;
class vtkRenderer;

namespace lb::render::detail {

// Per-axis 1st–99th percentile bounds of the shown points (all when `shown` is empty), from an even
// subsample; {0,-1,…} when there are none.
std::array<double, 6> robustBounds(const Frame& frame, std::span<const uint32_t> shown);
// Moves the camera along its view direction so the box's corners fill `fill` of the viewport.
void fitCameraToBox(vtkCamera* camera, const std::array<double, 6>& box, double aspect, double fill = 0.9);
// Dark or light: the background with the best worst-case contrast against the legend's colours
// (categorical legends; continuous ramps stay on dark).
std::array<double, 3> readableBackground(const Legend& legend);
bool isLight(const std::array<double, 3>& background);
// Hides every caption whose screen rectangle overlaps one drawn before it (in order).
void declutterCaptions(vtkRenderer* renderer, std::span<vtkBillboardTextActor3D* const> captions,
                       double pixelRatio);

}  // namespace lb::render::detail
