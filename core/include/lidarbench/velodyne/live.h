#pragma once
// Live Velodyne data over UDP, recording a sensor to pcap and replaying a capture to a socket.
//
// LiveSource binds udp://ADDR:PORT (ADDR 0.0.0.0 = every interface; a sensor sends to the broadcast
// address, which a socket bound to one unicast address does not receive), enlarges the receive buffer
// (SO_RCVBUFFORCE when permitted, else SO_RCVBUF up to the system limit), and decodes in a receiver thread
// with the same FrameAssembler as captures. Completed frames wait in a bounded queue; when the consumer is
// slower the oldest queued frame is dropped (the newest wins). Nothing is dropped silently: the counters
// tell datagrams received, rejected by the sensor-address filter, dropped by the kernel (SO_RXQ_OVFL),
// frames dropped from the queue and frames handed out late (a newer frame was already waiting).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lidarbench/frame_source.h"
#include "lidarbench/velodyne/decoder.h"

namespace lb::velodyne {

struct UdpSpec {
  uint32_t address = 0;  // IPv4, host byte order
  uint16_t port = 0;
  std::string text() const;  // "udp://a.b.c.d:port"
};
// "udp://ADDR:PORT": ADDR dotted IPv4 or "localhost", PORT 0-65535 (0 = any free port, for tests).
// Throws UsageError naming the spec.
UdpSpec parseUdpSpec(const std::string& spec);
uint32_t parseIpv4(const std::string& text, const std::string& what);
std::string formatIpv4(uint32_t address);

struct LiveOptions {
  UdpSpec endpoint;
  DecoderOptions decoder;
  std::optional<uint32_t> sensorAddress;  // accept datagrams from this address only
  int receiveBufferBytes = 32 << 20;
  size_t queueFrames = 4;
};

class LiveSource : public FrameSource {
 public:
  // Binds and starts receiving at once; throws lb::Error naming the endpoint when it cannot bind.
  explicit LiveSource(const LiveOptions& options);
  ~LiveSource() override;

  Kind kind() const override { return Kind::Live; }
  std::string name() const override;
  std::optional<int64_t> frameCount() const override { return std::nullopt; }
  Frame readFrame(int64_t index) override;  // throws: a live source has no random access
  // The frame `out` held is handed back to the decoder when a new one replaces it (its arrays become a
  // later frame's: a consumer reusing one Frame keeps the decoder from allocating); untouched otherwise.
  Status nextFrame(Frame& out, std::chrono::milliseconds timeout) override;
  // As nextFrame, with the slots of the frame's points when DecoderOptions::keepSlots.
  Status nextFrame(AssembledFrame& out, std::chrono::milliseconds timeout);
  void stop() override;  // nextFrame returns End from now on
  // Stops receiving and queues the frame in progress (marked partial); nextFrame then hands out what is
  // queued and returns End.
  void finishStream();
  double nominalRate() const override;
  Counters counters() const override;
  std::optional<SensorSetup> sensor() const override;

  uint16_t boundPort() const;      // the actual port (useful with port 0)
  int receiveBufferBytes() const;  // what the kernel granted
  // Seconds from the arrival (kernel timestamp) of the packet that completed a frame to the frame being
  // queued, for the most recent frames (at most 65536).
  std::vector<double> latencies() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

struct RecordOptions {
  UdpSpec endpoint;                              // data port
  uint16_t positionPort = kDefaultPositionPort;  // 0 = do not record position packets
  double seconds = 0;
  std::optional<uint32_t> sensorAddress;
  const std::atomic<bool>* cancel = nullptr;  // checked every 100 ms
  std::function<void()> onReady;              // called once the sockets are bound
};
struct RecordResult {
  int64_t dataPackets = 0, positionPackets = 0, rejectedSender = 0, droppedByKernel = 0, bytes = 0;
};
// Receives for `seconds` and writes every datagram with its arrival time, source and destination to a
// classic pcap that LidarView and Wireshark open (written atomically: nothing at `path` on failure).
RecordResult recordUdp(const RecordOptions& options, const std::string& path);

struct ReplayOptions {
  UdpSpec destination;  // data packets go here, and only here
  uint16_t positionPort =
      kDefaultPositionPort;  // position packets to destination address:positionPort; 0 = skip
  double rate = 1.0;         // 2 = twice the recorded pace
  bool loop = false;
  int64_t maxLoops = 0;  // with loop: stop after this many passes (0 = until cancelled)
  const std::atomic<bool>* cancel = nullptr;
};
struct ReplayResult {
  int64_t dataPackets = 0, positionPackets = 0, passes = 0;
  double seconds = 0;
};
// Sends a capture's Velodyne datagrams at their recorded pace (divided by `rate`).
ReplayResult replayCapture(const std::string& path, const ReplayOptions& options);

}  // namespace lb::velodyne
