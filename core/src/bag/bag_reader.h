#pragma once
// Storage-independent access to a ROS 2 bag: topics with their types and message counts, and the messages
// of one topic in timestamp order, read on demand. rosbag2 sqlite3 (.db3) and MCAP implement it.
// (Private to core.)
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lb::bag {

struct BagTopic {
  std::string name;
  std::string type;           // e.g. "sensor_msgs/msg/PointCloud2"
  std::string serialization;  // "cdr" (rosbag2 may leave it empty)
  int64_t messages = 0;
  int64_t firstNs = 0, lastNs = 0;  // bag (receive) times of the first and last message
};

// Where one message is; opaque to all but the reader that made it.
struct BagMessageRef {
  int64_t logTimeNs = 0;
  uint32_t file = 0;
  int64_t position = 0;  // sqlite rowid, or MCAP record offset
  int64_t inner = -1;    // MCAP: offset inside the decompressed chunk, -1 outside chunks
};

class BagReader {
 public:
  virtual ~BagReader() = default;
  virtual std::string path() const = 0;     // for messages
  virtual std::string storage() const = 0;  // "sqlite3" or "mcap"
  virtual const std::vector<BagTopic>& topics() const = 0;
  // The messages of `topic` ordered by receive time (ties in storage order).
  virtual std::vector<BagMessageRef> messages(const std::string& topic) = 0;
  // One message's serialised bytes. Throws lb::Error naming the file for unreadable storage.
  virtual std::vector<uint8_t> read(const BagMessageRef& ref) = 0;
};

// A bag folder (with metadata.yaml), a .db3 file or a .mcap file. Throws lb::Error naming the path.
std::unique_ptr<BagReader> openBagReader(const std::string& path);
// True when `path` looks like a bag: a folder with metadata.yaml, or a .db3 / .mcap file.
bool looksLikeBag(const std::string& path);

std::unique_ptr<BagReader> openSqliteBag(const std::vector<std::string>& files, const std::string& name);
std::unique_ptr<BagReader> openMcapBag(const std::vector<std::string>& files, const std::string& name);
// An MCAP file in memory (fuzzing, tests).
std::unique_ptr<BagReader> openMcapBytes(std::vector<uint8_t> bytes, const std::string& name);

}  // namespace lb::bag
