// libFuzzer: rosbag2 sqlite3 files (the input is written to a private temporary file, which sqlite opens
// read-only and immutable) through the bag source: topics, message order, every message type.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "bag/bag_reader.h"
#include "bag/bag_source.h"
#include "lidarbench/error.h"

using namespace lb::bag;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 22)) return 0;
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir ? dir : "/tmp") + "/fuzz_rosbag2_" + std::to_string(::getpid()) + ".db3";
  }();
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  try {
    auto reader = openBagReader(path);
    for (const BagTopic& t : reader->topics()) {
      try {
        BagSourceSpec spec;
        spec.path = path;
        spec.topic = t.name;
        BagSource source(openBagReader(path), spec, {});
        const int64_t n = std::min<int64_t>(*source.frameCount(), 8);
        for (int64_t i = n - 1; i >= 0; --i) source.readFrame(i).checkConsistent();
      } catch (const lb::Error&) {
      }
    }
  } catch (const lb::Error&) {
  }
  std::remove(path.c_str());
  return 0;
}
