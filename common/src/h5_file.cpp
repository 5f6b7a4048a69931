#include "bfsph/h5_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "bfsph/error.hpp"

namespace bfsph {

namespace {

struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  Handle(hid_t id_, herr_t (*close_)(hid_t)) : id(id_), close(close_) {}
  Handle(Handle&& o) noexcept : id(o.id), close(o.close) { o.id = -1; }
  Handle(const Handle&) = delete;
  ~Handle() {
    if (id >= 0) close(id);
  }
};

void silence_hdf5() {
  static const bool done = [] {
    // A file whose flush or close failed (a full disk: EFBIG, ENOSPC) stays half-closed in the
    // library, and HDF5's own atexit handler then crashes closing it (SIGSEGV in H5F__close_cb
    // after the error message, exit 139). Every file is closed explicitly, so the handler has
    // nothing else to do; this must come before any other HDF5 call.
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

}  // namespace

H5File H5File::create(const std::filesystem::path& path) {
  silence_hdf5();
  hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) throw RunError(path.string() + ": cannot create HDF5 file");
  return H5File(id, path);
}

H5File H5File::open_read(const std::filesystem::path& path) {
  silence_hdf5();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw InputError(path.string() + ": no such file");
  if (std::filesystem::is_directory(status))
    throw InputError(path.string() + ": is a folder, not an HDF5 file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(path.string() + ": is not a regular file (a FIFO, socket or device)");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw InputError(path.string() + ": not an HDF5 file (truncated or corrupted?)");
  hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) {
    // HDF5 locks a file it opens for writing (flock): a file held open by h5py or HDFView is
    // not corrupted, and the message should say which it is.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    const bool locked = fd >= 0 && ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    if (fd >= 0) ::close(fd);
    if (locked)
      throw InputError(path.string() +
                       ": is open for writing in another program (its HDF5 file lock is held: "
                       "h5py, HDFView?); close it there and try again");
    throw InputError(path.string() + ": cannot open HDF5 file (corrupted?)");
  }
  return H5File(id, path);
}

H5File::H5File(H5File&& other) noexcept
    : id_(other.id_), path_(std::move(other.path_)), checksums_(other.checksums_) {
  other.id_ = -1;
}

H5File::~H5File() {
  if (id_ >= 0) H5Fclose(id_);
}

void H5File::close() {
  if (id_ < 0) return;
  const bool ok = H5Fflush(id_, H5F_SCOPE_LOCAL) >= 0;
  const bool closed = H5Fclose(id_) >= 0;
  id_ = -1;
  if (!ok || !closed) throw WriteError(path_.string() + ": failed to write HDF5 file (disk full?)");
}

void H5File::write_raw(const std::string& name, hid_t mem_type, hid_t file_type, const void* data,
                       std::size_t n, bool compress) {
  Handle lcpl{H5Pcreate(H5P_LINK_CREATE), H5Pclose};
  H5Pset_create_intermediate_group(lcpl.id, 1);
  hsize_t dims[1] = {n};
  Handle space{H5Screate_simple(1, dims, nullptr), H5Sclose};
  Handle dcpl{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
  if ((compress || checksums_) && n > 0) {
    hsize_t chunk[1] = {std::min<hsize_t>(n, 65536)};
    H5Pset_chunk(dcpl.id, 1, chunk);
  }
  if (compress && n > 0) {
    H5Pset_shuffle(dcpl.id);
    H5Pset_deflate(dcpl.id, 4);
  }
  // Last, so that the checksum covers the bytes as stored.
  if (checksums_ && n > 0) H5Pset_fletcher32(dcpl.id);
  Handle set{H5Dcreate2(id_, name.c_str(), file_type, space.id, lcpl.id, dcpl.id, H5P_DEFAULT),
             H5Dclose};
  if (set.id < 0) throw RunError(path_.string() + ": cannot create dataset " + name);
  if (n > 0 && H5Dwrite(set.id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw WriteError(path_.string() + ": cannot write dataset " + name + " (disk full?)");
}

void H5File::write(const std::string& name, std::span<const double> data, Storage storage) {
  const bool f32 = storage == Storage::float32;
  write_raw(name, H5T_NATIVE_DOUBLE, f32 ? H5T_IEEE_F32LE : H5T_IEEE_F64LE, data.data(),
            data.size(), f32 || data.size() > 4096);
}

void H5File::write(const std::string& name, std::span<const std::int64_t> data) {
  write_raw(name, H5T_NATIVE_INT64, H5T_STD_I64LE, data.data(), data.size(), data.size() > 4096);
}

void H5File::write(const std::string& name, std::span<const std::int32_t> data) {
  write_raw(name, H5T_NATIVE_INT32, H5T_STD_I32LE, data.data(), data.size(), data.size() > 4096);
}

void H5File::write_text(const std::string& name, const std::string& text) {
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, std::max<std::size_t>(text.size(), 1));
  H5Tset_cset(type.id, H5T_CSET_UTF8);
  Handle lcpl{H5Pcreate(H5P_LINK_CREATE), H5Pclose};
  H5Pset_create_intermediate_group(lcpl.id, 1);
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle set{H5Dcreate2(id_, name.c_str(), type.id, space.id, lcpl.id, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose};
  std::string padded = text.empty() ? std::string(1, '\0') : text;
  if (set.id < 0 || H5Dwrite(set.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, padded.data()) < 0)
    throw RunError(path_.string() + ": cannot write " + name);
}

namespace {
template <class Writer>
void with_attribute(hid_t file, const std::filesystem::path& path, const std::string& object,
                    const std::string& key, hid_t type, Writer&& write) {
  Handle obj{H5Oopen(file, object.c_str(), H5P_DEFAULT), H5Oclose};
  if (obj.id < 0) throw RunError(path.string() + ": no object " + object);
  if (H5Aexists(obj.id, key.c_str()) > 0) H5Adelete(obj.id, key.c_str());
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attr{H5Acreate2(obj.id, key.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0 || write(attr.id) < 0)
    throw RunError(path.string() + ": cannot write attribute " + object + ":" + key);
}
}  // namespace

void H5File::set_attribute(const std::string& object, const std::string& key, double value) {
  with_attribute(id_, path_, object, key, H5T_IEEE_F64LE,
                 [&](hid_t a) { return H5Awrite(a, H5T_NATIVE_DOUBLE, &value); });
}

void H5File::set_attribute(const std::string& object, const std::string& key, std::int64_t value) {
  with_attribute(id_, path_, object, key, H5T_STD_I64LE,
                 [&](hid_t a) { return H5Awrite(a, H5T_NATIVE_INT64, &value); });
}

void H5File::set_attribute(const std::string& object, const std::string& key,
                           const std::string& value) {
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, std::max<std::size_t>(value.size(), 1));
  std::string padded = value.empty() ? std::string(1, '\0') : value;
  with_attribute(id_, path_, object, key, type.id,
                 [&](hid_t a) { return H5Awrite(a, type.id, padded.data()); });
}

bool H5File::exists(const std::string& name) const {
  // Checks each link on the path so that a missing parent group is "absent", not an error.
  std::string partial;
  std::size_t start = 1;
  while (start <= name.size()) {
    auto end = name.find('/', start);
    if (end == std::string::npos) end = name.size();
    partial = name.substr(0, end);
    if (H5Lexists(id_, partial.c_str(), H5P_DEFAULT) <= 0) return false;
    start = end + 1;
  }
  return true;
}

template <class T>
std::vector<T> H5File::read_raw(const std::string& name, hid_t mem_type) const {
  if (!exists(name)) throw InputError(path_.string() + ": missing dataset " + name);
  Handle set{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (set.id < 0) throw InputError(path_.string() + ": cannot open dataset " + name);
  Handle space{H5Dget_space(set.id), H5Sclose};
  if (H5Sget_simple_extent_ndims(space.id) != 1)
    throw InputError(path_.string() + ": dataset " + name + " is not one-dimensional");
  hsize_t dims[1] = {0};
  H5Sget_simple_extent_dims(space.id, dims, nullptr);
  std::vector<T> out(dims[0]);
  if (dims[0] > 0 && H5Dread(set.id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
    Handle dcpl{H5Dget_create_plist(set.id), H5Pclose};
    unsigned flags = 0;
    std::size_t n_values = 0;
    char filter_name[16];
    const bool checked =
        dcpl.id >= 0 &&
        H5Pget_filter_by_id2(dcpl.id, H5Z_FILTER_FLETCHER32, &flags, &n_values, nullptr,
                             sizeof filter_name, filter_name, nullptr) >= 0;
    throw InputError(
        path_.string() + ": cannot read dataset " + name +
        (checked ? " (corrupted: its checksum does not match the data)" : " (corrupted?)"));
  }
  return out;
}

std::vector<double> H5File::read_doubles(const std::string& name) const {
  return read_raw<double>(name, H5T_NATIVE_DOUBLE);
}
std::vector<std::int64_t> H5File::read_int64(const std::string& name) const {
  return read_raw<std::int64_t>(name, H5T_NATIVE_INT64);
}
std::vector<std::int32_t> H5File::read_int32(const std::string& name) const {
  return read_raw<std::int32_t>(name, H5T_NATIVE_INT32);
}

namespace {

// What bfsph writes for text (write_text, set_attribute): one fixed-length string in a scalar
// dataspace. The only text reader of every bfsph file: anything else — a variable-length string
// (h5py's default), an array of strings, a string of another shape — is refused in one message
// naming the file and the object, before a byte is read (reading an array into a buffer of one
// element overflowed the heap; a variable-length string read as fixed gave its pointer's bytes).
// `what` names the object ("dataset /case", "attribute /:format"); `read` fills a buffer of the
// given memory type.
template <class Read>
std::string read_fixed_string(const std::filesystem::path& path, const std::string& what,
                              hid_t file_type, hid_t space, Read&& read) {
  const std::string where = path.string() + ": " + what;
  const std::string expected = " (bfsph writes a scalar fixed-length string)";
  if (file_type < 0 || space < 0) throw InputError(where + ": cannot read it (corrupted?)");
  if (H5Tget_class(file_type) != H5T_STRING) throw InputError(where + " is not text" + expected);
  const htri_t variable = H5Tis_variable_str(file_type);
  if (variable < 0) throw InputError(where + ": cannot read its type (corrupted?)");
  if (variable > 0) throw InputError(where + " is a variable-length string" + expected);
  const auto shape = H5Sget_simple_extent_type(space);
  if (shape != H5S_SCALAR) {
    std::string found = "a null dataspace";
    if (shape == H5S_SIMPLE) {
      const hssize_t n = H5Sget_simple_extent_npoints(space);
      found = "an array of " + std::to_string(n) + " string" + (n == 1 ? "" : "s");
    }
    throw InputError(where + " is " + found + expected);
  }
  const std::size_t size = H5Tget_size(file_type);
  if (size == 0) throw InputError(where + ": cannot read its type (corrupted?)");
  // The memory type is built here, not taken from the file: a fixed-length C string of the same
  // size, so the buffer and the type agree whatever padding or character set the file declares.
  Handle mem{H5Tcopy(H5T_C_S1), H5Tclose};
  if (mem.id < 0 || H5Tset_size(mem.id, size) < 0 || H5Tset_strpad(mem.id, H5T_STR_NULLPAD) < 0 ||
      H5Tset_cset(mem.id, H5Tget_cset(file_type)) < 0)
    throw InputError(where + ": cannot read its type (corrupted?)");
  std::string out(size, '\0');
  if (read(mem.id, out.data()) < 0) throw InputError(where + ": cannot read it (corrupted?)");
  while (!out.empty() && out.back() == '\0') out.pop_back();
  return out;
}

// A numeric attribute must be one value: an array would be read past the one value given.
void require_scalar_attribute(const std::filesystem::path& path, const std::string& what,
                              hid_t attr) {
  Handle space{H5Aget_space(attr), H5Sclose};
  if (space.id < 0 || H5Sget_simple_extent_type(space.id) != H5S_SCALAR)
    throw InputError(path.string() + ": " + what +
                     " is not a single value (bfsph writes a scalar)");
}

}  // namespace

std::string H5File::read_text(const std::string& name) const {
  if (!exists(name)) throw InputError(path_.string() + ": missing dataset " + name);
  Handle set{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (set.id < 0) throw InputError(path_.string() + ": cannot open dataset " + name);
  Handle type{H5Dget_type(set.id), H5Tclose};
  Handle space{H5Dget_space(set.id), H5Sclose};
  return read_fixed_string(path_, "dataset " + name, type.id, space.id, [&](hid_t mem, char* buf) {
    return H5Dread(set.id, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
  });
}

namespace {
Handle open_attribute(hid_t file, const std::filesystem::path& path, const std::string& object,
                      const std::string& key) {
  if (H5Aexists_by_name(file, object.c_str(), key.c_str(), H5P_DEFAULT) <= 0)
    throw InputError(path.string() + ": missing attribute " + object + ":" + key);
  Handle attr{H5Aopen_by_name(file, object.c_str(), key.c_str(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose};
  if (attr.id < 0)
    throw InputError(path.string() + ": cannot open attribute " + object + ":" + key);
  return attr;
}
}  // namespace

bool H5File::has_attribute(const std::string& object, const std::string& key) const {
  return (object == "/" || exists(object)) &&
         H5Aexists_by_name(id_, object.c_str(), key.c_str(), H5P_DEFAULT) > 0;
}

double H5File::attribute_double(const std::string& object, const std::string& key) const {
  auto attr = open_attribute(id_, path_, object, key);
  require_scalar_attribute(path_, "attribute " + object + ":" + key, attr.id);
  double v = 0;
  if (H5Aread(attr.id, H5T_NATIVE_DOUBLE, &v) < 0)
    throw InputError(path_.string() + ": cannot read attribute " + object + ":" + key);
  return v;
}

std::int64_t H5File::attribute_int(const std::string& object, const std::string& key) const {
  auto attr = open_attribute(id_, path_, object, key);
  require_scalar_attribute(path_, "attribute " + object + ":" + key, attr.id);
  std::int64_t v = 0;
  if (H5Aread(attr.id, H5T_NATIVE_INT64, &v) < 0)
    throw InputError(path_.string() + ": cannot read attribute " + object + ":" + key);
  return v;
}

std::string H5File::attribute_text(const std::string& object, const std::string& key) const {
  auto attr = open_attribute(id_, path_, object, key);
  Handle type{H5Aget_type(attr.id), H5Tclose};
  Handle space{H5Aget_space(attr.id), H5Sclose};
  return read_fixed_string(path_, "attribute " + object + ":" + key, type.id, space.id,
                           [&](hid_t mem, char* buf) { return H5Aread(attr.id, mem, buf); });
}

void require_format(const H5File& file, const std::string& format, std::int64_t version) {
  if (!file.has_attribute("/", "format"))
    throw InputError(file.path().string() + ": not a " + format + " file (no format attribute)");
  // A format attribute of the wrong kind is named as such by attribute_text.
  const std::string found = file.attribute_text("/", "format");
  if (found != format)
    throw InputError(file.path().string() + ": is a \"" + printable(found) +
                     "\" file, expected \"" + format + "\"");
  const auto v = file.attribute_int("/", "version");
  if (v != version)
    throw InputError(file.path().string() + ": file version " + std::to_string(v) +
                     ", this build reads version " + std::to_string(version));
}

}  // namespace bfsph
