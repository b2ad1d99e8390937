// libFuzzer: MCAP files (records, chunks in every compression, summary and indexes, linear scan) and the
// bag source over them, reading (a bounded number of) frames of every readable topic.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bag/bag_reader.h"
#include "bag/bag_source.h"
#include "lidarbench/error.h"

using namespace lb::bag;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 22)) return 0;
  std::vector<BagTopic> topics;
  try {
    auto reader = openMcapBytes(std::vector<uint8_t>(data, data + size), "fuzz.mcap");
    topics = reader->topics();
    for (const BagTopic& t : topics) {
      const auto refs = reader->messages(t.name);
      for (size_t i = 0; i < refs.size() && i < 8; ++i) (void)reader->read(refs[i]);
    }
  } catch (const lb::Error&) {
    return 0;
  }
  for (const BagTopic& t : topics) {
    try {
      BagSourceSpec spec;
      spec.path = "fuzz.mcap";
      spec.topic = t.name;
      BagSource source(openMcapBytes(std::vector<uint8_t>(data, data + size), "fuzz.mcap"), spec, {});
      const int64_t n = std::min<int64_t>(*source.frameCount(), 8);
      for (int64_t i = n - 1; i >= 0; --i) source.readFrame(i).checkConsistent();
    } catch (const lb::Error&) {
    }
  }
  return 0;
}
