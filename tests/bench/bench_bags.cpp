// ROS 2 bag read + decode throughput (packets/s) against the same packets from a pcap, on one core.
//  * Vls128FromPcap / Vls128FromDb3 / Vls128FromMcap: the Nebula VLS-128 bag's 2193 packets, one decoding
//    pass each, read from a pcap we write from them, from the original rosbag2 sqlite3 file and from an
//    MCAP (zstd) we write from them.
//  * CaptureSource / McapSource: the HDL-32E capture as a source (index pass + every frame read), and the
//    same packets as an MCAP of VelodyneScan messages through the bag source.
//   build/bench/bench_bags --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <QTemporaryDir>
#include <filesystem>

#include "bag/bag_reader.h"
#include "bag/ros_messages.h"
#include "lidarbench/frame_source.h"
#include "lidarbench/io/bag.h"
#include "lidarbench/velodyne/packet_writer.h"
#include "test_support.h"
#include "velodyne/pcap_reader.h"
#include "velodyne/vls128.h"

using namespace lb;

namespace {

struct Files {
  QTemporaryDir dir;
  std::string db3, vlsPcap, vlsMcap, hdlPcap, hdlMcap;
  int64_t vlsPackets = 0, hdlPackets = 0;
};

const Files& files() {
  static Files* f = [] {
    auto* out = new Files;
    const std::string meta = test::testData("rosbag2/vls128/metadata.yaml");
    out->db3 = std::filesystem::path(meta).parent_path().string() + "/1614315746471294674_0.db3";
    out->vlsPcap = out->dir.filePath("vls.pcap").toStdString();
    out->vlsMcap = out->dir.filePath("vls.mcap").toStdString();
    auto reader = bag::openBagReader(out->db3);
    velodyne::PcapWriter pcap(out->vlsPcap);
    McapWriter mcap(out->vlsMcap);
    for (const auto& ref : reader->messages("/velodyne_packets")) {
      const auto bytes = reader->read(ref);
      const auto scan = bag::parseVelodyneScan(bytes);
      std::vector<std::vector<uint8_t>> packets;
      std::vector<double> times;
      for (const auto& p : scan.packets) {
        pcap.writeData(p.data, int64_t(p.stamp.sec) * 1000000 + p.stamp.nanosec / 1000);
        packets.emplace_back(p.data.begin(), p.data.end());
        times.push_back(p.stamp.seconds());
        ++out->vlsPackets;
      }
      mcap.writeVelodyneScan("/velodyne_packets", packets, times);
    }
    pcap.commit();
    mcap.close();
    out->hdlPcap = test::testData("velodyne/hdl32e_example.pcap");
    out->hdlMcap = out->dir.filePath("hdl.mcap").toStdString();
    out->hdlPackets = writeCaptureAsMcap(out->hdlPcap, out->hdlMcap).packets;
    return out;
  }();
  return *f;
}

velodyne::Vls128Assembler vlsDecoder() {
  velodyne::DecoderOptions o;
  o.returns = velodyne::ReturnMode::Dual;
  return velodyne::Vls128Assembler(o, velodyne::vls128DefaultCalibration());
}

void Vls128FromPcap(benchmark::State& state) {
  const Files& f = files();
  int64_t points = 0;
  for (auto _ : state) {
    auto decoder = vlsDecoder();
    decoder.setWarningsEnabled(false);
    std::vector<velodyne::AssembledFrame> frames;
    velodyne::detail::PcapFile pcap(f.vlsPcap);
    velodyne::detail::PcapRecord r;
    while (pcap.next(r)) {
      velodyne::detail::UdpDatagram udp;
      if (velodyne::detail::extractUdp(pcap.linkType(), r.data, udp) == velodyne::detail::FrameKind::Udp)
        decoder.addPacket(udp.payload, r.time, frames);
    }
    for (auto& fr : decoder.finish()) frames.push_back(std::move(fr));
    for (const auto& fr : frames) points += fr.points;
    benchmark::DoNotOptimize(frames);
  }
  state.SetItemsProcessed(state.iterations() * f.vlsPackets);
  state.counters["points"] = double(points) / double(state.iterations());
}

void vlsFromBag(benchmark::State& state, const std::string& path) {
  const Files& f = files();
  for (auto _ : state) {
    auto decoder = vlsDecoder();
    decoder.setWarningsEnabled(false);
    std::vector<velodyne::AssembledFrame> frames;
    auto reader = bag::openBagReader(path);
    for (const auto& ref : reader->messages("/velodyne_packets")) {
      const auto bytes = reader->read(ref);
      for (const auto& p : bag::parseVelodyneScan(bytes).packets) decoder.addPacket(p.data, p.stamp.seconds(), frames);
    }
    for (auto& fr : decoder.finish()) frames.push_back(std::move(fr));
    benchmark::DoNotOptimize(frames);
  }
  state.SetItemsProcessed(state.iterations() * f.vlsPackets);
}
void Vls128FromDb3(benchmark::State& state) {
  vlsFromBag(state, files().db3);
}
void Vls128FromMcap(benchmark::State& state) {
  vlsFromBag(state, files().vlsMcap);
}

void sourceReadAll(benchmark::State& state, const std::string& spec, int64_t packets) {
  for (auto _ : state) {
    auto source = openSource(spec);
    for (int64_t i = 0; i < *source->frameCount(); ++i) benchmark::DoNotOptimize(source->readFrame(i));
  }
  state.SetItemsProcessed(state.iterations() * packets);
}
void CaptureSource(benchmark::State& state) {
  sourceReadAll(state, files().hdlPcap, files().hdlPackets);
}
void McapSource(benchmark::State& state) {
  sourceReadAll(state, "bag:" + files().hdlMcap, files().hdlPackets);
}

}  // namespace

BENCHMARK(Vls128FromPcap)->Unit(benchmark::kMillisecond);
BENCHMARK(Vls128FromDb3)->Unit(benchmark::kMillisecond);
BENCHMARK(Vls128FromMcap)->Unit(benchmark::kMillisecond);
BENCHMARK(CaptureSource)->Unit(benchmark::kMillisecond);
BENCHMARK(McapSource)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
