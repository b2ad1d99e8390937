#pragma once
// The ROS 2 message types a bag source reads, decoded from CDR with the checks of CdrReader
// (velodyne_msgs/msg/VelodyneScan, sensor_msgs/msg/PointCloud2, sensor_msgs/msg/PointCloud), and the
// PointCloud2 encoding the MCAP writer uses. (Private to core.)
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lidarbench/frame.h"

namespace lb::bag {

inline constexpr const char* kVelodyneScanType = "velodyne_msgs/msg/VelodyneScan";
inline constexpr const char* kPointCloud2Type = "sensor_msgs/msg/PointCloud2";
inline constexpr const char* kPointCloudType = "sensor_msgs/msg/PointCloud";

struct RosTime {
  int32_t sec = 0;
  uint32_t nanosec = 0;
  bool isZero() const { return sec == 0 && nanosec == 0; }
  double seconds() const { return sec + nanosec * 1e-9; }
};

struct RosHeader {
  RosTime stamp;
  std::string frameId;
};

struct VelodyneScanMessage {
  struct Packet {
    RosTime stamp;
    std::span<const uint8_t> data;  // 1206 bytes, into the message buffer
  };
  RosHeader header;
  std::vector<Packet> packets;
};
// Throws CdrError for anything the bytes do not hold.
VelodyneScanMessage parseVelodyneScan(std::span<const uint8_t> message);

struct PointField {
  std::string name;
  uint32_t offset = 0;
  uint8_t datatype = 0;  // 1 INT8 2 UINT8 3 INT16 4 UINT16 5 INT32 6 UINT32 7 FLOAT32 8 FLOAT64
  uint32_t count = 1;
};
size_t pointFieldSize(uint8_t datatype);  // 0 for an unknown type

struct PointCloud2Message {
  RosHeader header;
  uint32_t height = 0, width = 0;
  std::vector<PointField> fields;
  bool isBigEndian = false;
  uint32_t pointStep = 0, rowStep = 0;
  std::span<const uint8_t> data;  // into the message buffer
  bool isDense = false;
};
// Also checks the layout: data holds row_step × height bytes, a row holds width × point_step, every field
// fits in point_step and has a known datatype.
PointCloud2Message parsePointCloud2(std::span<const uint8_t> message);

struct PointCloudMessage {
  RosHeader header;
  std::vector<float> x, y, z;
  std::vector<std::pair<std::string, std::vector<float>>> channels;
};
PointCloudMessage parsePointCloud(std::span<const uint8_t> message);

// Points of a cloud as a Frame: x, y, z (required), intensity, ring, time / t / time_stamp / timestamp,
// azimuth, return_type and label when present, of any numeric datatype. Points whose x, y or z is not
// finite (no return in an organised or non-dense cloud) are dropped and counted in `nonFinite`.
Frame pointCloud2ToFrame(const PointCloud2Message& cloud, int64_t& nonFinite);
Frame pointCloudToFrame(const PointCloudMessage& cloud, int64_t& nonFinite);

// An unorganised PointCloud2 (little endian, dense) of the frame's points: x y z intensity azimuth time
// as float32, ring as uint16, return_type as uint8 and, when the frame has labels, label as uint32.
std::vector<uint8_t> encodePointCloud2(const Frame& frame, RosTime stamp, const std::string& frameId);
// A VelodyneScan of raw 1206-byte packets, each with its stamp.
std::vector<uint8_t> encodeVelodyneScan(const RosHeader& header,
                                        const std::vector<std::pair<RosTime, std::vector<uint8_t>>>& packets);

}  // namespace lb::bag
