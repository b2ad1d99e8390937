#pragma once
// Range images of simulated frames, as BLAINDER's depth images: one pixel per ray, rows = lasers
// (servo planes, raster rows), row 0 = the highest; columns = azimuth steps left to right as the sensor
// sees them (spinning: column = firing sequence within the rotation, which starts at the 0° cut, so
// azimuth ≈ column × the azimuth step (+ less than one data block); width = the most sequences a rotation
// holds, whole Velodyne data blocks; servo and MEMS: the beams of a fan / row). 16-bit values:
//   range      round(range / rangeScale), 0 = no return; range along the beam from the laser (metres)
//   intensity  round(intensity × 256), intensity 0–255 as in the frame
//   label      class id;  instance  instance id (0 = none)
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lidarbench/sim/simulator.h"

namespace lb::sim {

struct RangeImage {
  int width = 0, height = 0;
  double rangeScale = 0.002;                                // metres per count
  double intensityScale = 256;                              // counts per intensity unit
  std::vector<uint16_t> range, intensity, label, instance;  // row-major, width × height
  size_t pixel(int row, int column) const { return static_cast<size_t>(row) * width + column; }
};

// The smallest of 1, 2, 4, 5, 10, 20, 50, 100 mm per count that covers the sensor's maximum range.
double rangeScaleFor(const SensorModel& sensor);
// Image size for the sensor: {width, height}. lb::UsageError for patterns without a grid (lissajous).
std::pair<int, int> rangeImageSize(const SensorModel& sensor);
// Row and column of ray `ray` of scan column `column` (firing sequence, servo step, raster row).
std::pair<int, int> rangeImagePixel(const SensorModel& sensor, size_t column, int ray);
RangeImage rangeImageOf(const SensorModel& sensor, const Scan& scan);

// Writes ROOT/range|intensity|label|instance/frame_NNNNNN.png (16-bit grayscale), ROOT/range_images.yaml
// (sizes, scales, what rows and columns are), classes.yaml, sensor.yaml and poses.csv, atomically as a
// whole. `progress(done)` after each frame; `summaries` (optional) gets the Table 1 figures per frame.
void writeRangeImages(const Simulator& simulator, int64_t frames, const std::string& root,
                      const std::function<void(int64_t)>& progress = {},
                      std::vector<FrameSummary>* summaries = nullptr);

}  // namespace lb::sim
