// Generator of airborne-like tiles of any size for the memory scaling runs (not a Google Benchmark):
//   build/bench/bench_big_cloud POINTS OUTDIR
// writes OUTDIR/cloud.bin (KITTI float32 x y z intensity, 16 B per point) and OUTDIR/truth/labels/
// frame_000000.label (packed labels: ground 1, vegetation 8, structure 11) plus truth/classes.yaml, in
// chunks, so the generator itself needs almost no memory. The scene: undulating terrain at about 20 points
// per m² (a square tile), 25 % of the points on flat-roofed buildings and 15 % in tree crowns.
// tests/bench/big_cloud_rss.sh runs convert/run/eval/render on such tiles under /usr/bin/time -v.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "lidarbench/class_table.h"

namespace {

constexpr uint32_t kGround = 1, kVegetation = 8, kStructure = 11;

float terrain(double x, double y) {
  return static_cast<float>(2.0 * std::sin(x * 0.013) * std::cos(y * 0.011) +
                            0.8 * std::sin(x * 0.051 + y * 0.03));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s POINTS OUTDIR\n", argv[0]);
    return 2;
  }
  const long long points = std::atoll(argv[1]);
  if (points < 1000) {
    std::fprintf(stderr, "POINTS must be at least 1000\n");
    return 2;
  }
  const std::filesystem::path out(argv[2]);
  std::filesystem::create_directories(out / "truth" / "labels");
  lb::ClassTable::builtin().save((out / "truth" / "classes.yaml").string());
  FILE* bin = std::fopen((out / "cloud.bin").c_str(), "wb");
  FILE* lab = std::fopen((out / "truth" / "labels" / "frame_000000.label").c_str(), "wb");
  if (!bin || !lab) {
    std::fprintf(stderr, "cannot write into %s\n", argv[2]);
    return 1;
  }
  const double side = std::sqrt(static_cast<double>(points) / 20.0);  // metres
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.03);
  constexpr size_t kChunk = 1 << 16;
  std::vector<float> xyzi;
  std::vector<uint32_t> labels;
  xyzi.reserve(4 * kChunk);
  labels.reserve(kChunk);
  for (long long i = 0; i < points; ++i) {
    const double x = u(rng) * side, y = u(rng) * side, kind = u(rng);
    const double g = terrain(x, y);
    double z = g + noise(rng);
    uint32_t label = kGround;
    // Buildings: 40 m cells, a 20 m square roof 6-14 m high in about two cells of three.
    const double cx = std::fmod(x, 40.0), cy = std::fmod(y, 40.0);
    const long long cell = static_cast<long long>(x / 40.0) * 7919 + static_cast<long long>(y / 40.0);
    if (kind < 0.25 && cell % 3 != 0) {
      const double bx = x - cx + 10.0 + 20.0 * u(rng), by = y - cy + 10.0 + 20.0 * u(rng);
      z = terrain(x - cx + 20.0, y - cy + 20.0) + 6.0 + static_cast<double>(cell % 9) + noise(rng);
      xyzi.insert(xyzi.end(), {static_cast<float>(bx), static_cast<float>(by), static_cast<float>(z), 40.0f});
      labels.push_back(kStructure);
    } else {
      if (kind < 0.40) {  // tree crowns: 1.5-12 m above the ground
        z = g + 1.5 + 10.5 * u(rng);
        label = kVegetation;
      }
      xyzi.insert(xyzi.end(), {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
                               static_cast<float>(label == kGround ? 20 : 60)});
      labels.push_back(label);
    }
    if (labels.size() == kChunk || i + 1 == points) {
      std::fwrite(xyzi.data(), sizeof(float), xyzi.size(), bin);
      std::fwrite(labels.data(), sizeof(uint32_t), labels.size(), lab);
      xyzi.clear();
      labels.clear();
    }
  }
  const bool ok = std::fclose(bin) == 0 && std::fclose(lab) == 0;
  std::printf("%s: %lld points, %.0f m x %.0f m\n", argv[2], points, side, side);
  return ok ? 0 : 1;
}
