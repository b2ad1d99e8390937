#include "io/hdf5_util.h"

#include <stdexcept>

namespace lb::io::h5 {

std::unique_lock<std::recursive_mutex> lock() {
  static std::recursive_mutex mutex;
  std::unique_lock<std::recursive_mutex> guard(mutex);
  static const bool quiet = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)quiet;
  return guard;
}

std::string lastError() {
  std::string message;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
        if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
        return 0;
      },
      &message);
  H5Eclear2(H5E_DEFAULT);
  return message;
}

Id& Id::operator=(Id&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}

void Id::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = -1;
}

namespace {

[[noreturn]] void fail(const std::string& what) {
  const std::string detail = lastError();
  throw std::runtime_error(detail.empty() ? what : what + " (" + detail + ")");
}

void check(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) fail(what);
  return id;
}

}  // namespace

// HDF5 1.10 callocs (and so zeroes) a 1 MB conversion and background buffer on every H5Dwrite unless
// the transfer properties bring their own; that zeroing cost more than writing the data. The buffers
// are only touched under lock().
hid_t transferProperties() {
  static std::vector<uint8_t> conversion(1 << 20), background(1 << 20);
  static const hid_t props = [] {
    const hid_t p = H5Pcreate(H5P_DATASET_XFER);
    if (p >= 0) H5Pset_buffer(p, conversion.size(), conversion.data(), background.data());
    return p;
  }();
  return props >= 0 ? props : H5P_DEFAULT;
}

std::string typeName(hid_t type) {
  switch (H5Tget_class(type)) {
    case H5T_INTEGER:
      return (H5Tget_sign(type) == H5T_SGN_NONE ? "uint" : "int") + std::to_string(8 * H5Tget_size(type));
    case H5T_FLOAT:
      return "float" + std::to_string(8 * H5Tget_size(type));
    case H5T_STRING:
      return "string";
    case H5T_COMPOUND:
      return "compound";
    case H5T_ARRAY:
      return "array";
    default:
      return "another type";
  }
}

bool sameNumericType(hid_t type, hid_t expected) {
  const H5T_class_t c = H5Tget_class(type);
  if (c != H5Tget_class(expected) || H5Tget_size(type) != H5Tget_size(expected)) return false;
  return c != H5T_INTEGER || H5Tget_sign(type) == H5Tget_sign(expected);
}

void writeDataset(hid_t parent, const char* name, hid_t type, const void* data, hsize_t count, uint32_t chunk,
                  int deflateLevel) {
  const std::string what = std::string("cannot write dataset '") + name + "'";
  Id space = spaceId(checked(H5Screate_simple(1, &count, nullptr), what));
  Id props = propertyId(checked(H5Pcreate(H5P_DATASET_CREATE), what));
  if (count > 0 && chunk > 0) {
    const hsize_t dims = std::min<hsize_t>(count, chunk);
    check(H5Pset_chunk(props.get(), 1, &dims), what);
    check(H5Pset_fill_time(props.get(), H5D_FILL_TIME_NEVER), what);  // every value is written anyway
    if (deflateLevel > 0) {
      check(H5Pset_shuffle(props.get()), what);  // byte planes first: floats compress much better
      check(H5Pset_deflate(props.get(), static_cast<unsigned>(deflateLevel)), what);
    }
  }
  Id set = datasetId(
      checked(H5Dcreate2(parent, name, type, space.get(), H5P_DEFAULT, props.get(), H5P_DEFAULT), what));
  if (count > 0) check(H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, transferProperties(), data), what);
}

void writeAttribute(hid_t object, const char* name, hid_t type, const void* data, hsize_t count) {
  const std::string what = std::string("cannot write attribute '") + name + "'";
  Id space =
      spaceId(checked(count == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr), what));
  Id attr = attributeId(checked(H5Acreate2(object, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), what));
  if (count > 0) check(H5Awrite(attr.get(), type, data), what);
}

void writeStringAttribute(hid_t object, const char* name, const std::string& value) {
  // Variable-length UTF-8, which h5py reads as str (fixed-length strings come back as bytes).
  const std::string what = std::string("cannot write attribute '") + name + "'";
  Id type = typeId(checked(H5Tcopy(H5T_C_S1), what));
  check(H5Tset_size(type.get(), H5T_VARIABLE), what);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), what);
  const char* text = value.c_str();
  writeAttribute(object, name, type.get(), &text, 1);
}

namespace {

Id openAttribute(hid_t object, const char* name) {
  const htri_t exists = H5Aexists(object, name);
  if (exists <= 0) return {};
  return attributeId(
      checked(H5Aopen(object, name, H5P_DEFAULT), std::string("cannot open attribute '") + name + "'"));
}

hssize_t elements(hid_t attr, const char* name) {
  Id space = spaceId(checked(H5Aget_space(attr), std::string("cannot read attribute '") + name + "'"));
  if (H5Sget_simple_extent_ndims(space.get()) > 1)
    throw std::runtime_error(std::string("attribute '") + name + "' must be a scalar or a list");
  return H5Sget_simple_extent_npoints(space.get());
}

}  // namespace

std::optional<std::string> readStringAttribute(hid_t object, const char* name) {
  Id attr = openAttribute(object, name);
  if (!attr.valid()) return std::nullopt;
  Id type = typeId(checked(H5Aget_type(attr.get()), std::string("cannot read attribute '") + name + "'"));
  if (H5Tget_class(type.get()) != H5T_STRING || elements(attr.get(), name) != 1)
    throw std::runtime_error(std::string("attribute '") + name + "' must be one string, not " +
                             typeName(type.get()));
  const std::string what = std::string("cannot read attribute '") + name + "'";
  if (H5Tis_variable_str(type.get()) > 0) {  // as h5py writes str attributes
    Id mem = typeId(checked(H5Tcopy(H5T_C_S1), what));
    check(H5Tset_size(mem.get(), H5T_VARIABLE), what);
    check(H5Tset_cset(mem.get(), H5Tget_cset(type.get())), what);
    char* text = nullptr;
    check(H5Aread(attr.get(), mem.get(), &text), what);
    std::string out = text ? text : "";
    H5free_memory(text);
    return out;
  }
  const size_t size = H5Tget_size(type.get());
  if (size > (size_t(1) << 26)) throw std::runtime_error(std::string("attribute '") + name + "' is too long");
  std::string out(size, '\0');
  check(H5Aread(attr.get(), type.get(), out.data()), what);
  out.resize(out.find('\0') == std::string::npos ? size : out.find('\0'));
  return out;
}

std::optional<std::vector<double>> readDoubleAttribute(hid_t object, const char* name) {
  Id attr = openAttribute(object, name);
  if (!attr.valid()) return std::nullopt;
  Id type = typeId(checked(H5Aget_type(attr.get()), std::string("cannot read attribute '") + name + "'"));
  const H5T_class_t c = H5Tget_class(type.get());
  if (c != H5T_FLOAT && c != H5T_INTEGER)
    throw std::runtime_error(std::string("attribute '") + name + "' must be numbers, not " +
                             typeName(type.get()));
  const hssize_t n = elements(attr.get(), name);
  if (n < 0 || n > 1000000) throw std::runtime_error(std::string("attribute '") + name + "' is too long");
  std::vector<double> out(static_cast<size_t>(n));
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, out.data()),
        std::string("cannot read attribute '") + name + "'");
  return out;
}

std::optional<int64_t> readIntegerAttribute(hid_t object, const char* name) {
  Id attr = openAttribute(object, name);
  if (!attr.valid()) return std::nullopt;
  Id type = typeId(checked(H5Aget_type(attr.get()), std::string("cannot read attribute '") + name + "'"));
  if (H5Tget_class(type.get()) != H5T_INTEGER || elements(attr.get(), name) != 1)
    throw std::runtime_error(std::string("attribute '") + name + "' must be one integer, not " +
                             typeName(type.get()));
  int64_t v = 0;
  check(H5Aread(attr.get(), H5T_NATIVE_INT64, &v), std::string("cannot read attribute '") + name + "'");
  return v;
}

}  // namespace lb::io::h5
