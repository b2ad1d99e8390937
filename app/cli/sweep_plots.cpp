// The sweep's plots/ rendered offscreen (OSMesa, no display) with the VTK charts of widgets/render:
// registered with the core sweep engine when this executable starts, so `sweep` and a merge of sweep
// parts both draw them. Without the renderer nothing is registered and the sweep says so.
#include "lidarbench/tune/sweep.h"

#ifdef LB_HAVE_RENDER
#include "render/image.h"
#include "render/offscreen_renderer.h"
#include "render/sweep_charts.h"
#endif

namespace lb::cli {
#ifdef LB_HAVE_RENDER
namespace {

std::vector<std::string> renderSweepPlots(const tune::SweepPlotInput& in, const std::string& plotsDir) {
  std::vector<std::string> files;
  auto charts = render::sweepCharts(in);
  if (charts.empty()) return files;
  render::OffscreenRenderer renderer(900, 600);
  for (auto& [name, chart] : charts) {
    render::writePng(plotsDir + "/" + name, renderer.render(chart->renderer()));
    files.push_back(name);
  }
  return files;
}

const bool registered = [] {
  tune::setSweepPlotter(&renderSweepPlots);
  return true;
}();

}  // namespace
#endif
}  // namespace lb::cli
