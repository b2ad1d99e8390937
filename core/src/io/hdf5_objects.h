#pragma once
// The in-file record of an object (the `objects` compound dataset), shared by the HDF5 writer and source.
#include <cstdint>

#include "io/hdf5_util.h"

namespace lb::io::h5 {

struct ObjectRecord {
  uint32_t id;
  uint16_t classId;
  double centroid[3], min[3], max[3];
  double yaw, score;
};

// The compound type of ObjectRecord with member names id, class, centroid, min, max, yaw, score; `file`
// picks the little-endian file types, otherwise the native memory layout.
Id objectType(bool file);

}  // namespace lb::io::h5
