// A small RAII layer over the HDF5 C API: the handful of things bfsph files need (1-D datasets,
// optional float32 + deflate, text, attributes), with errors that name the file and the object.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace bfsph {

enum class Storage { float64, float32 };

class H5File {
 public:
  static H5File create(const std::filesystem::path& path);  // truncates
  static H5File open_read(const std::filesystem::path& path);
  H5File(H5File&& other) noexcept;
  H5File& operator=(H5File&&) = delete;
  H5File(const H5File&) = delete;
  ~H5File();

  void write(const std::string& name, std::span<const double> data,
             Storage storage = Storage::float64);
  void write(const std::string& name, std::span<const std::int64_t> data);
  void write(const std::string& name, std::span<const std::int32_t> data);
  void write_text(const std::string& name, const std::string& text);
  void set_attribute(const std::string& object, const std::string& key, double value);
  void set_attribute(const std::string& object, const std::string& key, std::int64_t value);
  void set_attribute(const std::string& object, const std::string& key, const std::string& value);

  bool exists(const std::string& name) const;
  bool has_attribute(const std::string& object, const std::string& key) const;
  std::vector<double> read_doubles(const std::string& name) const;
  std::vector<std::int64_t> read_int64(const std::string& name) const;
  std::vector<std::int32_t> read_int32(const std::string& name) const;
  std::string read_text(const std::string& name) const;
  double attribute_double(const std::string& object, const std::string& key) const;
  std::int64_t attribute_int(const std::string& object, const std::string& key) const;
  std::string attribute_text(const std::string& object, const std::string& key) const;

  // Every dataset written after this call carries HDF5's Fletcher32 checksum (chunked storage):
  // a flipped bit then fails the read, named, instead of entering a run. Readers need nothing.
  void checksum_datasets() { checksums_ = true; }

  // Flushes and closes; errors (e.g. a full disk) throw here rather than in the destructor.
  void close();
  const std::filesystem::path& path() const { return path_; }

 private:
  H5File(hid_t id, std::filesystem::path path) : id_(id), path_(std::move(path)) {}
  void write_raw(const std::string& name, hid_t mem_type, hid_t file_type, const void* data,
                 std::size_t n, bool compress);
  template <class T>
  std::vector<T> read_raw(const std::string& name, hid_t mem_type) const;
  hid_t id_ = -1;
  std::filesystem::path path_;
  bool checksums_ = false;
};

// Checks `format` and `version` root attributes; throws InputError naming the file otherwise.
void require_format(const H5File& file, const std::string& format, std::int64_t version);

}  // namespace bfsph
