// Velodyne decoding throughput (packets/s, and as a multiple of real time: 754 packets/s single return,
// 1508 dual) on one core, over long streams made by looping the shared captures; and the live path's frame
// latency at 1508 packets/s on loopback (packet arrival → frame queued), p50 and p99.
//   build/bench/bench_velodyne --benchmark_min_time=2
// The real captures come from tests/data (a missing one is reported as an error of that benchmark).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "lidarbench/atomic_file.h"
#include "lidarbench/velodyne/capture.h"
#include "lidarbench/velodyne/live.h"
#include "lidarbench/velodyne/packet_writer.h"
#include "test_support.h"

using namespace lb;
using namespace lb::velodyne;

namespace {

constexpr double kSingleRate = 754.0, kDualRate = 1508.0;

struct Record {
  double time;
  std::vector<uint8_t> frame;  // Ethernet frame
};

// Classic pcap, Ethernet: every record (data and position packets).
std::vector<Record> records(const std::string& path) {
  const std::vector<uint8_t> d = readFileBytes(path);
  std::vector<Record> out;
  size_t off = 24;
  while (off + 16 <= d.size()) {
    const auto u32 = [&](size_t o) {
      return d[o] | (d[o + 1] << 8) | (d[o + 2] << 16) | (uint32_t(d[o + 3]) << 24);
    };
    const uint32_t incl = u32(off + 8);
    const double t = u32(off) + u32(off + 4) * 1e-6;
    off += 16;
    if (off + incl > d.size()) break;
    out.push_back({t, std::vector<uint8_t>(d.begin() + static_cast<ptrdiff_t>(off),
                                           d.begin() + static_cast<ptrdiff_t>(off + incl))});
    off += incl;
  }
  return out;
}

// Data payloads of a capture looped until `count` packets.
std::vector<std::vector<uint8_t>> loopedPayloads(const std::string& path, size_t count) {
  std::vector<std::vector<uint8_t>> one;
  for (const Record& r : records(path))
    if (r.frame.size() == 1248) one.emplace_back(r.frame.begin() + 42, r.frame.end());
  std::vector<std::vector<uint8_t>> out;
  while (!one.empty() && out.size() < count) out.push_back(one[out.size() % one.size()]);
  return out;
}

// A synthetic VLP-16 dual-return stream (1508 packets/s) turning at 10 Hz.
std::vector<DataPacket> syntheticDual(int packets) {
  DataPacketWriter writer(Model::Vlp16, ReturnMode::Dual);
  std::vector<DataPacket> out;
  const ModelSpec& s = modelSpec(Model::Vlp16);
  for (int k = 0; static_cast<int>(out.size()) < packets; ++k) {
    Firing f;
    f.timeUs = 1000.0 + k * s.sequencePeriodUs;
    f.azimuthDeg = 3600e-6 * (k * s.sequencePeriodUs);
    for (int l = 0; l < 16; ++l) {
      f.strongest[static_cast<size_t>(l)] = {5.0 + 0.3 * l + 0.5 * std::sin(k * 0.01),
                                             static_cast<uint8_t>(60 + l)};
      f.last[static_cast<size_t>(l)] = {
          (l % 3) ? 7.0 + 0.3 * l : f.strongest[static_cast<size_t>(l)].distanceM,
          static_cast<uint8_t>((l % 3) ? 20 : 60 + l)};
    }
    if (auto p = writer.add(f)) out.push_back(*p);
  }
  return out;
}

void decodeStream(benchmark::State& state, const std::vector<std::vector<uint8_t>>& payloads, Model model,
                  double realRate) {
  DecoderOptions o;
  o.model = model;
  int64_t points = 0;
  for (auto _ : state) {
    FrameAssembler a(o);
    std::vector<AssembledFrame> frames;
    for (const auto& p : payloads) {
      a.addPacket(p, 0.0, frames);
      frames.clear();  // consume: a real consumer takes each frame
    }
    benchmark::DoNotOptimize(a.finish());
    for (const auto& [k, v] : a.counters())
      if (k == "points") points = v;
  }
  const double packets = static_cast<double>(state.iterations()) * static_cast<double>(payloads.size());
  state.SetItemsProcessed(static_cast<int64_t>(packets));
  state.counters["packets_per_s"] = benchmark::Counter(packets, benchmark::Counter::kIsRate);
  state.counters["x_real_time"] = benchmark::Counter(packets / realRate, benchmark::Counter::kIsRate);
  state.counters["points_per_packet"] = static_cast<double>(points) / static_cast<double>(payloads.size());
}

void BM_DecodeVlp16Looped(benchmark::State& state) {
  const std::string path = test::testData("velodyne/vlp16_one_rotation.pcap");
  if (path.empty()) return state.SkipWithError("tests/data: vlp16_one_rotation.pcap missing");
  static const auto payloads = loopedPayloads(path, 75400);  // 100 s of VLP-16
  decodeStream(state, payloads, Model::Vlp16, kSingleRate);
}
BENCHMARK(BM_DecodeVlp16Looped)->Unit(benchmark::kMillisecond);

void BM_DecodeHdl32eLooped(benchmark::State& state) {
  const std::string path = test::testData("velodyne/hdl32e_example.pcap");
  if (path.empty()) return state.SkipWithError("tests/data: hdl32e_example.pcap missing");
  static const auto payloads = loopedPayloads(path, 75400);
  decodeStream(state, payloads, Model::Hdl32e, kSingleRate);
}
BENCHMARK(BM_DecodeHdl32eLooped)->Unit(benchmark::kMillisecond);

void BM_DecodeVlp16DualSynthetic(benchmark::State& state) {
  static const auto packets = [] {
    std::vector<std::vector<uint8_t>> out;
    for (const DataPacket& p : syntheticDual(150800)) out.emplace_back(p.bytes.begin(), p.bytes.end());
    return out;
  }();
  decodeStream(state, packets, Model::Vlp16, kDualRate);
}
BENCHMARK(BM_DecodeVlp16DualSynthetic)->Unit(benchmark::kMillisecond);

// The whole file path: libpcap, link layers, the index pass and random access to every frame.
void BM_CaptureIndexAndReadAll(benchmark::State& state) {
  const std::string path = test::testData("velodyne/vlp16_one_rotation.pcap");
  if (path.empty()) return state.SkipWithError("tests/data: vlp16_one_rotation.pcap missing");
  const std::string longCapture =
      (std::filesystem::temp_directory_path() / "lidarbench_bench_vlp16_long.pcap").string();
  static bool written = false;
  static int64_t dataPackets = 0;
  if (!written) {
    const std::vector<Record> one = records(path);
    PcapWriter w(longCapture);
    const double span = one.back().time - one.front().time + 0.0013;
    for (int pass = 0; pass < 900; ++pass)  // ~100 s
      for (const Record& r : one) {
        w.writeFrame(r.frame, static_cast<int64_t>((r.time + pass * span) * 1e6));
        dataPackets += r.frame.size() == 1248;
      }
    w.commit();
    written = true;
  }
  for (auto _ : state) {
    VelodyneCapture cap(longCapture, DecoderOptions{});
    for (int64_t i = 0; i < *cap.frameCount(); ++i) benchmark::DoNotOptimize(cap.readFrame(i));
  }
  const double packets = static_cast<double>(state.iterations()) * static_cast<double>(dataPackets);
  state.SetItemsProcessed(static_cast<int64_t>(packets));
  state.counters["packets_per_s"] = benchmark::Counter(packets, benchmark::Counter::kIsRate);
  state.counters["x_real_time"] = benchmark::Counter(packets / kSingleRate, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CaptureIndexAndReadAll)->Unit(benchmark::kMillisecond);

// Live: a sender paces a VLP-16 dual stream at 1508 packets/s to 127.0.0.1; the latency of each frame is
// the time from the kernel's arrival stamp of the packet that completed it to the frame being queued.
void BM_LiveLatencyDual1508(benchmark::State& state) {
  // 15 s of packets (150 rotations) in a capture stamped 1/1508 s apart; replayCapture paces them.
  const std::string capture =
      (std::filesystem::temp_directory_path() / "lidarbench_bench_dual.pcap").string();
  {
    PcapWriter w(capture);
    int64_t t = 1'700'000'000'000'000;
    for (const DataPacket& p : syntheticDual(static_cast<int>(kDualRate * 15))) {
      w.writeData(p, t);
      t += static_cast<int64_t>(1e6 / kDualRate);
    }
    w.commit();
  }
  std::vector<double> lat;
  Counters counters;
  for (auto _ : state) {
    LiveOptions o;
    o.endpoint = parseUdpSpec("udp://127.0.0.1:0");
    o.decoder.returns = ReturnMode::Dual;
    LiveSource live(o);
    std::thread consumer([&] {
      Frame f;
      while (live.nextFrame(f, std::chrono::milliseconds(500)) != FrameSource::Status::End) {
      }
    });
    ReplayOptions r;
    r.destination = UdpSpec{0x7F000001, live.boundPort()};
    r.positionPort = 0;
    replayCapture(capture, r);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    live.stop();
    consumer.join();
    lat = live.latencies();
    counters = live.counters();
  }
  std::sort(lat.begin(), lat.end());
  if (lat.empty()) return state.SkipWithError("no frames received");
  const auto pct = [&](double q) {
    return lat[std::min(lat.size() - 1, static_cast<size_t>(q * static_cast<double>(lat.size())))];
  };
  state.counters["frames"] = static_cast<double>(lat.size());
  state.counters["latency_p50_us"] = pct(0.50) * 1e6;
  state.counters["latency_p99_us"] = pct(0.99) * 1e6;
  state.counters["latency_max_us"] = lat.back() * 1e6;
  for (const auto& [k, v] : counters)
    if (k == "dropped_by_kernel" || k == "frames_dropped" || k == "received")
      state.counters[k] = static_cast<double>(v);
}
BENCHMARK(BM_LiveLatencyDual1508)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
