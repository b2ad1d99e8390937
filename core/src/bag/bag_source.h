#pragma once
// A topic of a ROS 2 bag as a Recording (lidarbench/io/bag.h). (Private to core.)
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "bag/bag_reader.h"
#include "lidarbench/frame_source.h"
#include "lidarbench/velodyne/decoder.h"
#include "velodyne/vls128.h"

namespace lb::bag {

struct BagSourceSpec {
  std::string path;
  std::string topic;        // empty: the only readable topic
  std::string model;        // Velodyne model name; "vls128" selects the VLS-128 decoder
  std::string returnMode;   // overrides SourceOptions::returnMode when set
  std::string calibration;  // VLS-128 calibration YAML; empty = built-in table
  velodyne::Vls128Interpolation interpolation = velodyne::Vls128Interpolation::Driver;
};
// Parses "bag:PATH?k=v&…" (or a bare path); throws UsageError for an unknown key.
BagSourceSpec parseBagSpec(const std::string& spec);

class BagSource : public FrameSource {
 public:
  BagSource(const BagSourceSpec& spec, const SourceOptions& options);
  // Over an opened reader (fuzzing, tests); spec.path names it in messages.
  BagSource(std::unique_ptr<BagReader> reader, const BagSourceSpec& spec, const SourceOptions& options);
  ~BagSource() override;

  Kind kind() const override { return Kind::Recording; }
  std::string name() const override { return name_; }
  std::optional<int64_t> frameCount() const override { return frameTotal_; }
  Frame readFrame(int64_t index) override;
  double nominalRate() const override { return rate_; }
  Counters counters() const override;
  std::optional<SensorSetup> sensor() const override { return sensor_; }
  std::optional<FrameLabels> truth(const Frame& frame) override;

  const std::string& topic() const { return topic_.name; }
  const std::string& topicType() const { return topic_.type; }
  // Frames whose time came from the bag's receive time (no header stamp).
  int64_t framesTimedByBag() const { return timedByBag_; }

 private:
  struct PacketFrame {
    int64_t firstPacket = 0;  // global packet sequence
    int firstBlock = 0;
    int64_t points = 0;
  };
  class Decoder;

  [[noreturn]] void fail(int64_t message, const std::string& what) const;
  std::shared_ptr<const std::vector<uint8_t>> message(int64_t index);
  std::vector<std::pair<double, std::span<const uint8_t>>> packetsOf(int64_t index,
                                                                     const std::vector<uint8_t>& bytes);
  void indexPackets();
  Frame readCloud(int64_t index);
  Frame readPacketFrame(int64_t index);
  std::unique_ptr<Decoder> makeDecoder(bool countOnly) const;

  std::string name_;
  std::unique_ptr<BagReader> reader_;
  BagTopic topic_;
  std::vector<BagMessageRef> messages_;
  enum class Content { Packets, Cloud2, Cloud } content_ = Content::Cloud2;
  SourceOptions options_;
  velodyne::DecoderOptions decoder_;
  bool vls128_ = false;
  velodyne::Vls128Interpolation interpolation_ = velodyne::Vls128Interpolation::Driver;
  velodyne::Vls128Calibration calibration_{};
  std::optional<velodyne::Model> model_;
  std::vector<int64_t> messageFirstPacket_;  // global sequence of each message's first packet
  std::vector<PacketFrame> packetFrames_;
  int64_t frameTotal_ = 0;
  double rate_ = 0;
  std::optional<SensorSetup> sensor_;
  Counters decodeCounters_;
  int64_t timedByBag_ = 0, nonFinite_ = 0;
  bool warnedBagTime_ = false;
  std::mutex mutex_;
  std::map<int64_t, std::shared_ptr<const std::vector<uint8_t>>> cache_;  // a few recent messages
};

}  // namespace lb::bag
