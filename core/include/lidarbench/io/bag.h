#pragma once
// ROS 2 bags (rosbag2 sqlite3 folders or .db3 files, and MCAP files) as sources, without a ROS installation.
//
// SOURCE: bag:PATH[?topic=NAME&model=vls128&return=dual&calibration=FILE] — or PATH itself when it is a
// bag folder (metadata.yaml), a .db3 or an .mcap file. Topics of type velodyne_msgs/msg/VelodyneScan are
// decoded like a capture (frame N = rotation N); sensor_msgs/msg/PointCloud2 and sensor_msgs/msg/PointCloud
// give one frame per message. Without topic= the bag's only such topic is used.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lidarbench/frame.h"

namespace lb {

struct BagTopicInfo {
  std::string name, type, serialization;
  int64_t messages = 0;
  int64_t firstNs = 0, lastNs = 0;  // receive times in the bag
  bool supported = false;           // a type a bag source can read
};

struct BagInfo {
  std::string path;
  std::string storage;  // "sqlite3" or "mcap"
  std::vector<BagTopicInfo> topics;
};

// True for "bag:…" and for a path that is a bag (folder with metadata.yaml, .db3, .mcap).
bool isBagSource(const std::string& spec);
// Topics, types, counts and times of a bag (spec as for a source; its query is ignored).
BagInfo describeBag(const std::string& spec);

// Writes an MCAP file (ros2msg schemas, cdr messages, one chunk per `chunkBytes` of messages, zstd or
// lz4 or uncompressed chunks, message indexes and a summary section). Output is atomic: close() renames a
// temporary file into place; a writer destroyed without close() leaves nothing behind.
class McapWriter {
 public:
  enum class Compression { None, Zstd, Lz4 };
  McapWriter(const std::string& path, Compression compression = Compression::Zstd,
             uint64_t chunkBytes = uint64_t(4) << 20);
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // A frame as sensor_msgs/msg/PointCloud2 on `topic` (x y z intensity azimuth time ring return_type, and
  // label when the frame has labels), stamped with the frame's timestamp.
  void writePointCloud(const std::string& topic, const Frame& frame, const std::string& frameId = "lidar");
  // One velodyne_msgs/msg/VelodyneScan message of 1206-byte packets with their receive times (seconds).
  void writeVelodyneScan(const std::string& topic, const std::vector<std::vector<uint8_t>>& packets,
                         const std::vector<double>& packetTimes, const std::string& frameId = "velodyne");
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace lb

namespace lb {

struct CaptureToMcapResult {
  int64_t packets = 0, messages = 0;
};
// The Velodyne data packets of a capture (pcap/pcapng, UDP port 2368, 1206-byte payloads) as
// velodyne_msgs/msg/VelodyneScan messages on `topic`, one per rotation (a new message where the first
// block's azimuth wraps), each packet stamped with its capture time. The bag then decodes exactly like the
// capture. Throws lb::Error naming the file.
CaptureToMcapResult writeCaptureAsMcap(const std::string& capturePath, const std::string& mcapPath,
                                       const std::string& topic = "/velodyne_packets",
                                       McapWriter::Compression compression = McapWriter::Compression::Zstd);

}  // namespace lb
