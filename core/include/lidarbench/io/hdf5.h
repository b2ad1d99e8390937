#pragma once
// Recordings as one HDF5 file (BLAINDER's output format): a group per frame under /frames with every
// point field, the labels, the objects and the sensor pose, and file attributes for the sensor, the
// scene, the seed and the class table. Datasets are chunked and deflate-compressed; h5py and h5dump read
// them. The HDF5 library stays behind this header (no HDF5 types here).
//
//   /                      attributes: format "lidarbench-hdf5", format_version 1, source, scene, seed,
//                          sensor (model), sensor_pose [x y z roll pitch yaw], sensor_elevations [deg…],
//                          classes (classes.yaml text), frame_count
//   /frames/frame_NNNNNN   attributes: index, timestamp (s), partial (0/1), origin [x y z] (f64),
//                          attributes (Frame attribute bits), pose [x y z roll pitch yaw] when known
//     x y z            float32 [n]  metres, relative to origin
//     intensity        float32 [n]    ring uint16 [n]    azimuth float32 [n] (deg)
//     time_offset      float32 [n] (s since the frame's first point)    return_index uint8 [n]
//     gps_time         float64 [n]  only when the frame has GPS times
//     labels           uint32  [n]  class | instance << 16, when labeled
//     objects          compound [m] {id u32, class u16, centroid f64[3], min f64[3], max f64[3], yaw f64,
//                                    score f64} in the frame's coordinates (relative to origin)
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lidarbench/class_table.h"
#include "lidarbench/frame_source.h"
#include "lidarbench/labels.h"
#include "lidarbench/sensor.h"

namespace lb {

struct Hdf5Metadata {
  std::string source;  // what the frames came from (sim:…, a file, a dataset root)
  std::string scene;   // simulated scene name, empty otherwise
  std::optional<uint64_t> seed;
  std::optional<SensorSetup> sensor;
  ClassTable classes = ClassTable::builtin();
};

struct Hdf5WriteOptions {
  int deflateLevel = 1;          // 0 = no compression, 1–9 as gzip (1: fast, most of the gain)
  uint32_t chunkPoints = 65536;  // points per chunk
};

// Writes frames one by one into a temp file beside `path`; commit() puts the file in place atomically.
// Destroyed without commit(), nothing appears. Throws lb::Error naming the file.
class Hdf5Writer {
 public:
  Hdf5Writer(const std::string& path, const Hdf5Metadata& metadata, const Hdf5WriteOptions& options = {});
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;
  // Appends group frame_NNNNNN (N = frames written so far). `truth` may be null; its points, when
  // present, must match the frame's point count.
  void writeFrame(const Frame& frame, const FrameLabels* truth = nullptr,
                  const std::optional<Pose>& pose = std::nullopt);
  int64_t framesWritten() const;
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// True when the file starts with the HDF5 signature.
bool isHdf5File(const std::string& path);

// An HDF5 recording as a SOURCE: frame i = the i-th group of /frames (by name), labels and objects as
// its truth. Every structural problem (missing group or dataset, wrong type or shape, lengths that
// disagree) is one lb::Error naming the file and the group.
class Hdf5Source : public FrameSource {
 public:
  Hdf5Source(const std::string& path, const SourceOptions& options = {});
  ~Hdf5Source() override;
  Kind kind() const override { return Kind::Recording; }
  std::string name() const override;
  std::optional<int64_t> frameCount() const override;
  Frame readFrame(int64_t index) override;
  std::optional<SensorSetup> sensor() const override;
  std::optional<FrameLabels> truth(const Frame& frame) override;
  const Hdf5Metadata& metadata() const;
  // The pose stored with frame `index`, if any.
  std::optional<Pose> pose(int64_t index);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lb
