#pragma once
// Scan structure of a ring-less frame from a spinning multi-laser sensor: the laser index (ring, 0 =
// lowest) and the firing azimuth of every point, reconstructed from the geometry and the point order.
// Many real clouds carry neither (KITTI .bin, most PLY/LAS, Ouster PCDs exported without the ring field).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lidarbench/frame.h"

namespace lb {

struct ScanStructure {
  std::vector<uint16_t> ring;  // per point; kNoRing for points at the sensor (no return)
  std::vector<float> azimuth;  // degrees in [0, 360), clockwise from x seen from above (Velodyne)
  int rings = 0;
  // How the rings were found: "sensor_table" (the known sensor's elevations), "scan_lines" (the point
  // order sweeps one laser after another, as in KITTI files) or "elevation_clusters".
  std::string method;
};

// Reconstructs the scan structure; nullopt with `why` set (English, for a message) when the points do not
// come from a spinning sensor at the frame's origin. `elevationsDeg`: the sensor's laser elevations when
// known (tried first), else empty.
std::optional<ScanStructure> reconstructScanStructure(const Frame& frame,
                                                      const std::vector<double>& elevationsDeg,
                                                      std::string* why = nullptr);

// Copies the reconstruction into the frame (ring and, when the frame has none, azimuth).
void applyScanStructure(Frame& frame, const ScanStructure& s);

}  // namespace lb
