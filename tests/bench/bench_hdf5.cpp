// HDF5 write speed against PCD binary on the same frames in the same run: 20 simulated VLP-16 conveyor
// frames (about 29,000 points each, labels included), written as one HDF5 recording (deflate 1 with
// shuffle, the default; deflate 0; deflate 6) and as one PCD binary file per frame (atomic writes, as
// simulate and convert do), plus the PCD encoder alone (no disk).
//   build/bench/bench_hdf5 --benchmark_min_time=2
// items_per_second is points per second.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "lidarbench/dataset.h"
#include "lidarbench/io/formats.h"
#include "lidarbench/io/hdf5.h"
#include "lidarbench/sim/sim_source.h"

namespace {

struct Recording {
  std::vector<lb::Frame> frames;
  std::vector<lb::FrameLabels> truth;
  int64_t points = 0;
};

const Recording& recording() {
  static const Recording r = [] {
    Recording out;
    auto sim = lb::sim::makeSimulator(lb::sim::parseSimSpec("sim:conveyor?seed=1"));
    for (int i = 0; i < 20; ++i) {
      lb::FrameLabels t;
      out.frames.push_back(sim->frame(i, &t));
      out.points += static_cast<int64_t>(out.frames.back().size());
      out.truth.push_back(std::move(t));
    }
    return out;
  }();
  return r;
}

std::string scratch(const char* name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

void BM_Hdf5Write(benchmark::State& state) {
  const Recording& r = recording();
  lb::Hdf5WriteOptions options;
  options.deflateLevel = static_cast<int>(state.range(0));
  const std::string path = scratch("lidarbench_bench.h5");
  int64_t bytes = 0;
  for (auto _ : state) {
    lb::Hdf5Writer w(path, {}, options);
    for (size_t i = 0; i < r.frames.size(); ++i) w.writeFrame(r.frames[i], &r.truth[i], lb::Pose{});
    w.commit();
    bytes = static_cast<int64_t>(std::filesystem::file_size(path));
  }
  std::filesystem::remove(path);
  state.SetItemsProcessed(state.iterations() * r.points);
  state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_Hdf5Write)->Arg(1)->Arg(0)->Arg(6)->Unit(benchmark::kMillisecond);

void BM_PcdBinaryWriteFiles(benchmark::State& state) {
  const Recording& r = recording();
  const std::string dir = scratch("lidarbench_bench_pcd");
  std::filesystem::create_directories(dir);
  int64_t bytes = 0;
  for (auto _ : state) {
    bytes = 0;
    for (size_t i = 0; i < r.frames.size(); ++i) {
      const std::string path = dir + "/" + lb::frameStem(static_cast<int64_t>(i)) + ".pcd";
      lb::writeFrameFile(path, r.frames[i], lb::FileFormat::Pcd, r.truth[i].points);
      bytes += static_cast<int64_t>(std::filesystem::file_size(path));
    }
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * r.points);
  state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_PcdBinaryWriteFiles)->Unit(benchmark::kMillisecond);

void BM_PcdBinaryEncodeOnly(benchmark::State& state) {
  const Recording& r = recording();
  for (auto _ : state)
    for (size_t i = 0; i < r.frames.size(); ++i) {
      auto bytes = lb::encodePcd(r.frames[i], r.truth[i].points, lb::PcdEncoding::Binary);
      benchmark::DoNotOptimize(bytes.data());
    }
  state.SetItemsProcessed(state.iterations() * r.points);
}
BENCHMARK(BM_PcdBinaryEncodeOnly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
