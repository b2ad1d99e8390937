#pragma once
// A thin RAII layer over the HDF5 C API for the HDF5 writer and source (private to core).
#include <hdf5.h>

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace lb::io::h5 {

// Debian's serial HDF5 is not built thread-safe: every call into the library holds this lock. It also
// switches off HDF5's own printing of its error stack (we turn errors into one message).
std::unique_lock<std::recursive_mutex> lock();
// The innermost description on the HDF5 error stack of this thread, or "" (e.g. "unable to open file").
std::string lastError();

class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept;
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { reset(); }
  void reset();
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

inline Id fileId(hid_t id) {
  return Id(id, H5Fclose);
}
inline Id groupId(hid_t id) {
  return Id(id, H5Gclose);
}
inline Id datasetId(hid_t id) {
  return Id(id, H5Dclose);
}
inline Id spaceId(hid_t id) {
  return Id(id, H5Sclose);
}
inline Id typeId(hid_t id) {
  return Id(id, H5Tclose);
}
inline Id attributeId(hid_t id) {
  return Id(id, H5Aclose);
}
inline Id propertyId(hid_t id) {
  return Id(id, H5Pclose);
}

// Transfer properties for H5Dwrite/H5Dread with conversion buffers of our own (HDF5 1.10 would calloc
// and zero 2 MB per call otherwise). Use under lock().
hid_t transferProperties();

// "float32", "uint16", "compound", … of a stored type (for messages).
std::string typeName(hid_t type);
// True when `type` is an integer/float of exactly this class, size and signedness as `expected`.
bool sameNumericType(hid_t type, hid_t expected);

// Writing. `name` is a dataset or attribute name; every failure throws std::runtime_error with the
// HDF5 message (the callers add the file and group).
void writeDataset(hid_t parent, const char* name, hid_t type, const void* data, hsize_t count, uint32_t chunk,
                  int deflateLevel);
void writeAttribute(hid_t object, const char* name, hid_t type, const void* data, hsize_t count);
void writeStringAttribute(hid_t object, const char* name, const std::string& value);

// Reading attributes: nullopt when absent; std::runtime_error with a readable reason when present
// but of the wrong type or shape.
std::optional<std::string> readStringAttribute(hid_t object, const char* name);
std::optional<std::vector<double>> readDoubleAttribute(hid_t object, const char* name);
std::optional<int64_t> readIntegerAttribute(hid_t object, const char* name);

}  // namespace lb::io::h5
