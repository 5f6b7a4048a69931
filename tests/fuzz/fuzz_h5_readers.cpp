// Structure-aware libFuzzer harness for the readers of bfsph's HDF5 files: case.h5, run.h5, the
// checkpoint and a snapshot. The input does not become the file's bytes (HDF5's own parser would
// be the target then); it is a program of edits to a valid file of a small real run: the first
// byte picks the file, then each edit replaces one dataset or attribute of it by one of another
// type (float, integer, fixed or variable-length string, compound), shape (scalar, empty, null,
// 2-D, one element more or fewer, much longer) and content (the input's bytes: NaN, huge, control
// characters), or removes it, or puts a group in its place. That is what a user's h5py script or
// another tool writes. The contract is the readers' with bfsph-solve and bfsph-postprocess: the
// file is read, or an InputError naming it in one line is thrown; anything else is a bug.
//
// The base run: the folder named by BFSPH_FUZZ_H5_RUN (scripts/fuzz.sh makes it), holding
// case.h5, run.h5, checkpoint.h5 and snapshots/snap_000001.h5.
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "bfsph/case_config.hpp"
#include "bfsph/case_file.hpp"
#include "bfsph/error.hpp"
#include "bfsph/run_folder.hpp"

namespace fs = std::filesystem;

namespace {

const char* const file_names[] = {"case.h5", "checkpoint.h5", "snapshots/snap_000001.h5", "run.h5"};
constexpr int file_count = 4;

fs::path work_run;  // a private copy of the base run, restored before each input
std::string base_bytes[file_count];

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "fuzz_h5_readers: cannot read %s\n", path.c_str());
    std::abort();
  }
  return {std::istreambuf_iterator<char>(in), {}};
}

void restore(int which) {
  std::ofstream out(work_run / file_names[which], std::ios::binary | std::ios::trunc);
  out << base_bytes[which];
}

// The input, consumed byte by byte; zeros once it is exhausted.
struct Bytes {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  bool empty() const { return at >= size; }
  std::uint8_t next() { return at < size ? data[at++] : 0; }
  void fill(void* buffer, std::size_t n) {
    auto* out = static_cast<std::uint8_t*>(buffer);
    for (std::size_t k = 0; k < n; ++k) out[k] = size ? data[(at + k) % size] : 0;
    at += std::min<std::size_t>(n, 16);  // the content comes from the input without using it up
  }
};

struct Object {
  std::string path;       // of the dataset or group, from the root
  std::string attribute;  // empty for the object itself
  hssize_t count = 1;     // elements
};

herr_t collect_attribute(hid_t location, const char* name, const H5A_info_t*, void* out) {
  auto& objects = *static_cast<std::vector<Object>*>(out);
  hid_t a = H5Aopen(location, name, H5P_DEFAULT);
  hid_t space = H5Aget_space(a);
  hssize_t n = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  H5Aclose(a);
  char object_name[1024];
  H5Iget_name(location, object_name, sizeof object_name);
  objects.push_back({object_name, name, n});
  return 0;
}

herr_t collect_link(hid_t root, const char* name, const H5L_info_t*, void* out) {
  auto& objects = *static_cast<std::vector<Object>*>(out);
  hid_t o = H5Oopen(root, name, H5P_DEFAULT);
  if (o < 0) return 0;
  hssize_t n = 1;
  if (H5Iget_type(o) == H5I_DATASET) {
    hid_t space = H5Dget_space(o);
    n = H5Sget_simple_extent_npoints(space);
    H5Sclose(space);
  }
  objects.push_back({std::string("/") + name, "", n});
  hsize_t index = 0;
  H5Aiterate2(o, H5_INDEX_NAME, H5_ITER_INC, &index, collect_attribute, out);
  H5Oclose(o);
  return 0;
}

// A datatype and the bytes of `count` elements of it, from the input.
struct Value {
  hid_t type = -1;
  std::vector<std::uint8_t> bytes;
  std::vector<std::string> strings;  // variable-length strings: the storage behind `pointers`
  std::vector<const char*> pointers;
  const void* data() const {
    return pointers.empty() ? static_cast<const void*>(bytes.data()) : pointers.data();
  }
};

Value make_value(std::uint8_t kind, std::size_t count, Bytes& in) {
  Value v;
  switch (kind % 9) {
    case 0:
      v.type = H5Tcopy(H5T_NATIVE_DOUBLE);
      break;
    case 1:
      v.type = H5Tcopy(H5T_NATIVE_FLOAT);
      break;
    case 2:
      v.type = H5Tcopy(H5T_NATIVE_INT8);
      break;
    case 3:
      v.type = H5Tcopy(H5T_NATIVE_INT32);
      break;
    case 4:
      v.type = H5Tcopy(H5T_NATIVE_INT64);
      break;
    case 5:
      v.type = H5Tcopy(H5T_NATIVE_UINT64);
      break;
    case 6:
      v.type = H5Tcopy(H5T_C_S1);
      H5Tset_size(v.type, 1 + kind / 9 % 24);
      H5Tset_strpad(v.type, kind & 1 ? H5T_STR_NULLTERM : H5T_STR_NULLPAD);
      break;
    case 7: {
      v.type = H5Tcopy(H5T_C_S1);
      H5Tset_size(v.type, H5T_VARIABLE);
      for (std::size_t k = 0; k < count; ++k) {
        std::string s(in.next() % 20, '\0');
        in.fill(s.data(), s.size());
        v.strings.push_back(s.c_str());  // up to the first NUL, as C strings are stored
      }
      for (const auto& s : v.strings) v.pointers.push_back(s.c_str());
      return v;
    }
    default:
      v.type = H5Tcreate(H5T_COMPOUND, 16);
      H5Tinsert(v.type, "a", 0, H5T_NATIVE_DOUBLE);
      H5Tinsert(v.type, "b", 8, H5T_NATIVE_INT64);
      break;
  }
  v.bytes.resize(count * H5Tget_size(v.type));
  in.fill(v.bytes.data(), v.bytes.size());
  return v;
}

// A dataspace for an object that had n elements; its element count goes to `count`.
hid_t make_space(std::uint8_t kind, hssize_t n, std::size_t& count) {
  const auto m = static_cast<hsize_t>(std::max<hssize_t>(n, 0));
  hsize_t dims[2] = {m, 2};
  switch (kind % 8) {
    case 0:
      count = 1;
      return H5Screate(H5S_SCALAR);
    case 1:
      count = 0;
      return H5Screate(H5S_NULL);
    case 2:
      dims[0] = 0;
      break;
    case 3:
      dims[0] = m > 0 ? m - 1 : 0;
      break;
    case 4:
      dims[0] = m + 1;
      break;
    case 5:
      count = 2 * m;
      return H5Screate_simple(2, dims, nullptr);
    case 6:
      dims[0] = std::min<hsize_t>(4 * m + 1000, 200000);
      break;
    default:
      dims[0] = m;
      break;
  }
  count = dims[0];
  return H5Screate_simple(1, dims, nullptr);
}

void edit(hid_t file, const Object& target, Bytes& in) {
  const std::uint8_t op = in.next(), type_kind = in.next(), shape_kind = in.next();
  if (target.attribute.empty()) {
    if (target.path == "/") return;
    H5Ldelete(file, target.path.c_str(), H5P_DEFAULT);
    if (op % 8 == 0) return;  // removed
    if (op % 8 == 1) {
      hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
      H5Pset_create_intermediate_group(lcpl, 1);
      H5Gclose(H5Gcreate2(file, target.path.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT));
      H5Pclose(lcpl);
      return;
    }
    std::size_t count = 0;
    hid_t space = make_space(shape_kind, target.count, count);
    Value v = make_value(type_kind, count, in);
    hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    hid_t d = H5Dcreate2(file, target.path.c_str(), v.type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    if (d >= 0 && count > 0) H5Dwrite(d, v.type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    if (d >= 0) H5Dclose(d);
    H5Pclose(lcpl);
    H5Sclose(space);
    H5Tclose(v.type);
    return;
  }
  hid_t o = H5Oopen(file, target.path.c_str(), H5P_DEFAULT);
  if (o < 0) return;
  H5Adelete(o, target.attribute.c_str());
  if (op % 8 != 0) {
    std::size_t count = 0;
    hid_t space = make_space(shape_kind, target.count, count);
    Value v = make_value(type_kind, count, in);
    hid_t a = H5Acreate2(o, target.attribute.c_str(), v.type, space, H5P_DEFAULT, H5P_DEFAULT);
    if (a >= 0 && count > 0) H5Awrite(a, v.type, v.data());
    if (a >= 0) H5Aclose(a);
    H5Sclose(space);
    H5Tclose(v.type);
  }
  H5Oclose(o);
}

void read_with_bfsph(int which, const fs::path& path) {
  using namespace bfsph;
  switch (which) {
    case 0: {
      const auto data = read_case_file(path);
      parse_case_text(data.resolved_toml, path.string() + ":/case", path.parent_path(), false);
      run_identity(data);
      break;
    }
    case 1:
      read_checkpoint(path);
      read_checkpoint_log(path);
      read_run_identity(path, checkpoint_format, checkpoint_version);
      break;
    case 2:
      read_snapshot(path);
      break;
    default:
      check_run_file(path.parent_path());
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* base = std::getenv("BFSPH_FUZZ_H5_RUN");
  if (!base) {
    std::fprintf(stderr, "fuzz_h5_readers: set BFSPH_FUZZ_H5_RUN to a run folder\n");
    std::abort();
  }
  work_run = fs::temp_directory_path() / ("bfsph-fuzz-h5-" + std::to_string(getpid()));
  fs::create_directories(work_run / "snapshots");
  for (int k = 0; k < file_count; ++k) {
    base_bytes[k] = slurp(fs::path(base) / file_names[k]);
    restore(k);
  }
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::atexit([] { fs::remove_all(work_run); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in{data, size};
  const int which = in.next() % file_count;
  const fs::path path = work_run / file_names[which];
  restore(which);
  {
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl);
    H5Pclose(fapl);
    if (file < 0) std::abort();
    std::vector<Object> objects;
    objects.push_back({"/", "", 1});
    hsize_t index = 0;
    H5Aiterate2(file, H5_INDEX_NAME, H5_ITER_INC, &index, collect_attribute, &objects);
    H5Lvisit(file, H5_INDEX_NAME, H5_ITER_INC, collect_link, &objects);
    for (int edits = 0; edits < 4 && !in.empty(); ++edits)
      edit(file, objects[in.next() % objects.size()], in);
    H5Fclose(file);
  }
  try {
    read_with_bfsph(which, path);
  } catch (const bfsph::InputError& e) {
    const std::string what = e.what();
    if (what.find(path.filename().string()) == std::string::npos ||
        what.find('\n') != std::string::npos) {
      std::fprintf(stderr, "message does not name %s in one line: %s\n", path.c_str(), e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not an InputError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
