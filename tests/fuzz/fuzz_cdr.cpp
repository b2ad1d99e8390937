// libFuzzer: the CDR reader through the ROS 2 message types a bag source reads (VelodyneScan, PointCloud2
// with its conversion to a frame, PointCloud). Whatever PointCloud2 accepts must survive our encoding.
#include <cstddef>
#include <cstdint>
#include <span>

#include "bag/ros_messages.h"
#include "fuzz_common.h"

using namespace lb::bag;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 22)) return 0;
  const std::span<const uint8_t> bytes(data, size);
  try {
    const VelodyneScanMessage scan = parseVelodyneScan(bytes);
    for (const auto& p : scan.packets)
      if (p.data.size() != 1206 || p.data.data() < data || p.data.data() + 1206 > data + size)
        lb::fuzz::finding("VelodyneScan packet outside the message");
  } catch (const lb::Error&) {
  }
  try {
    int64_t nonFinite = 0;
    const lb::Frame f = pointCloud2ToFrame(parsePointCloud2(bytes), nonFinite);
    f.checkConsistent();
    lb::Frame g = f;
    g.attributes |= lb::Frame::kIntensity | lb::Frame::kRing | lb::Frame::kAzimuth | lb::Frame::kTime |
                    lb::Frame::kReturn;
    const auto again = encodePointCloud2(g, {1, 2}, "fuzz");
    int64_t n2 = 0;
    if (pointCloud2ToFrame(parsePointCloud2(again), n2).size() + size_t(n2) != f.size())
      lb::fuzz::finding("PointCloud2 round trip changed the point count");
  } catch (const lb::Error&) {
  }
  try {
    int64_t nonFinite = 0;
    pointCloudToFrame(parsePointCloud(bytes), nonFinite).checkConsistent();
  } catch (const lb::Error&) {
  }
  return 0;
}
