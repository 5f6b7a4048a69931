#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "bfsph/case_file.hpp"
#include "bfsph/error.hpp"
#include "bfsph/h5_file.hpp"
#include "run_command.hpp"
#include "temp_dir.hpp"

namespace bfsph {
namespace {

CaseData small_case() {
  CaseData d;
  d.resolved_toml = "[case]\nname = \"x\"\n";
  d.dx = 0.1;
  d.bottom = CubicSpline({0, 1, 2, 3}, {0, 0.5, 0.2, 0});
  d.samples.x = {0, 1};
  d.samples.h_input = d.samples.h = d.samples.dh = d.samples.d2h = {0, 0};
  for (int i = 0; i < 10; ++i) d.particles.add(i, ParticleKind::fluid, 0.1 * i, 0.05, 0.01);
  d.particles.add(10, ParticleKind::wall, 0, -0.05, 0.01);
  return d;
}

TEST(CaseFile, RoundTrips) {
  testing::TempDir dir;
  const auto d = small_case();
  write_case_file(dir.path() / "case.h5", d);
  const auto r = read_case_file(dir.path() / "case.h5");
  EXPECT_EQ(r.resolved_toml, d.resolved_toml);
  EXPECT_EQ(r.particles.xi, d.particles.xi);
  EXPECT_EQ(r.particles.kind, d.particles.kind);
  EXPECT_EQ(r.particles.id, d.particles.id);
  EXPECT_DOUBLE_EQ(r.bottom.value(1.3), d.bottom.value(1.3));
  // Nothing but the file itself is left behind by the atomic write.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(CaseFile, TruncatedFileIsAClearError) {
  testing::TempDir dir;
  write_case_file(dir.path() / "case.h5", small_case());
  std::filesystem::resize_file(dir.path() / "case.h5", 700);
  try {
    read_case_file(dir.path() / "case.h5");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("case.h5"), std::string::npos) << e.what();
  }
}

TEST(CaseFile, ForeignAndWrongVersionFilesAreRejected) {
  testing::TempDir dir;
  {
    auto f = H5File::create(dir.path() / "other.h5");
    f.set_attribute("/", "format", std::string("something-else"));
    f.set_attribute("/", "version", std::int64_t{1});
    f.close();
  }
  EXPECT_THROW(read_case_file(dir.path() / "other.h5"), InputError);
  {
    auto f = H5File::create(dir.path() / "future.h5");
    f.set_attribute("/", "format", std::string(case_file_format));
    f.set_attribute("/", "version", std::int64_t{99});
    f.close();
  }
  try {
    read_case_file(dir.path() / "future.h5");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("file version 99"), std::string::npos) << e.what();
  }
  std::ofstream(dir.path() / "text.h5") << "not hdf5";
  EXPECT_THROW(read_case_file(dir.path() / "text.h5"), InputError);
  // A format of another tool's making is quoted on one line (a newline in it made two; found by
  // the HDF5 readers' fuzzer), and not at any length.
  {
    auto f = H5File::create(dir.path() / "odd.h5");
    f.set_attribute("/", "format", std::string("a\nb") + std::string(200, 'c'));
    f.set_attribute("/", "version", std::int64_t{1});
    f.close();
  }
  try {
    read_case_file(dir.path() / "odd.h5");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "odd.h5").string() + ": is a \"a\\x0Ab" +
                                         std::string(61, 'c') +
                                         "...\" file, expected \"bfsph-case\"");
  }
}

TEST(CaseFile, RunIdentityIgnoresTimeAndCommentsAndNothingElse) {
  const auto base = [] {
    auto d = small_case();
    d.resolved_toml =
        "# Source: /a/case.toml\n[case]\nname = \"x\"\n\n[physics]\ng = 9.81\nrho = 1000\n\n"
        "[time]\nend = 1\noutput_interval = 0.1\n\n[ppe]\ntolerance = 1e-8\n\n[[gauge]]\n"
        "name = \"G1\"\nx = 0.5\n";
    return d;
  };
  const auto id = run_identity(base());
  EXPECT_EQ(id.size(), 16u);
  const auto with_text = [&](const std::string& from, const std::string& to) {
    auto d = base();
    d.resolved_toml.replace(d.resolved_toml.find(from), from.size(), to);
    return run_identity(d);
  };
  // What may change between the parts of one run.
  EXPECT_EQ(with_text("/a/case.toml", "/b/case.toml"), id);
  EXPECT_EQ(with_text("end = 1", "end = 2"), id);
  EXPECT_EQ(with_text("output_interval = 0.1", "output_interval = 0.05"), id);
  EXPECT_EQ(with_text("name = \"G1\"", "name = \"G2\""), id);
  EXPECT_EQ(with_text("x = 0.5\n", "x = 0.5\n\n[[probe]]\nname = \"P\"\nx = 0.5\ny = 0.1\n"), id);
  // What may not.
  EXPECT_NE(with_text("g = 9.81", "g = 30"), id);
  EXPECT_NE(with_text("rho = 1000", "rho = 500"), id);
  EXPECT_NE(with_text("tolerance = 1e-8", "tolerance = 1e-6"), id);
  auto d = base();
  d.particles.zeta[3] += 1e-12;
  EXPECT_NE(run_identity(d), id);
  d = base();
  d.dx = 0.05;
  EXPECT_NE(run_identity(d), id);
  d = base();
  d.bottom = CubicSpline({0, 1, 2, 3}, {0, 0.5, 0.2, 0.01});
  EXPECT_NE(run_identity(d), id);
}

TEST(H5File, Float32StorageIsReadBackAsDouble) {
  testing::TempDir dir;
  std::vector<double> v{1.0, 2.5, -3.25};
  {
    auto f = H5File::create(dir.path() / "a.h5");
    f.write("/g/v", v, Storage::float32);
    f.set_attribute("/", "k", std::int64_t{7});
    f.close();
  }
  auto f = H5File::open_read(dir.path() / "a.h5");
  EXPECT_EQ(f.read_doubles("/g/v"), v);
  EXPECT_FALSE(f.exists("/g/w"));
  EXPECT_FALSE(f.exists("/h/w"));
  EXPECT_TRUE(f.has_attribute("/", "k"));
  EXPECT_FALSE(f.has_attribute("/", "j"));
  EXPECT_FALSE(f.has_attribute("/h", "k"));
}

// ---- text that bfsph did not write -------------------------------------------------------------

// A case.h5 edited with h5py, whose strings are variable-length by default; `edit` is Python with
// `h` the open file and `np` numpy.
std::filesystem::path edited_case(const testing::TempDir& dir, const std::string& edit) {
  const auto path = dir.path() / "case.h5";
  write_case_file(path, small_case());
  const auto r = testing::run_command(
      "/usr/bin/python3 -c 'import sys, h5py, numpy as np\n"
      "h = h5py.File(sys.argv[1], \"r+\")\n" +
      edit + "\nh.close()' " + testing::quoted(path));
  EXPECT_EQ(r.status, 0) << r.output;
  return path;
}

void expect_input_error(const std::filesystem::path& path, const std::vector<std::string>& parts) {
  try {
    read_case_file(path);
    ADD_FAILURE() << "expected an error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    for (const auto& part : parts)
      EXPECT_NE(what.find(part), std::string::npos) << "expected \"" << part << "\" in " << what;
  }
}

struct ForeignText {
  const char* name;
  const char* edit;     // Python, on h5py.File h
  const char* message;  // besides the file's path
};

// The reproductions of the robustness report: each overflowed the heap or the stack, or read a
// pointer's bytes as text. Every one is now one InputError naming the file and the object.
const ForeignText foreign_texts[] = {
    {"case_as_string_array",
     "t = h[\"case\"][()]; del h[\"case\"]; h[\"case\"] = np.array([t] * 2000)",
     "dataset /case is an array of 2000 strings"},
    {"case_as_variable_length_string",
     "t = h[\"case\"][()].decode(); del h[\"case\"]; h[\"case\"] = t",
     "dataset /case is a variable-length string"},
    {"case_as_one_element_array",
     "t = h[\"case\"][()]; del h[\"case\"]; h[\"case\"] = np.array([t])",
     "dataset /case is an array of 1 string"},
    {"case_as_number", "del h[\"case\"]; h[\"case\"] = 3.5", "dataset /case is not text"},
    {"format_as_string_array",
     "h.attrs.create(\"format\", np.array([b\"bfsph-case\"] * 4000, dtype=\"S10\"))",
     "attribute /:format is an array of 4000 strings"},
    {"format_as_variable_length_string", "h.attrs[\"format\"] = \"bfsph-case\"",
     "attribute /:format is a variable-length string"},
    {"version_as_array", "h.attrs[\"version\"] = np.array([1] * 4000, dtype=np.int64)",
     "attribute /:version is not a single value"},
    {"dx_as_array", "h.attrs[\"dx\"] = np.array([0.1] * 4000)",
     "attribute /:dx is not a single value"},
};

class ForeignTextCase : public ::testing::TestWithParam<ForeignText> {};

TEST_P(ForeignTextCase, IsOneErrorNamingTheFileAndTheObject) {
  testing::TempDir dir;
  const auto path = edited_case(dir, GetParam().edit);
  expect_input_error(path, {path.string() + ": ", GetParam().message});
}

INSTANTIATE_TEST_SUITE_P(H5File, ForeignTextCase, ::testing::ValuesIn(foreign_texts),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(H5File, FixedLengthTextOfEveryPaddingReadsBack) {
  // What bfsph writes, and the same text as h5py writes a fixed-length (numpy "S") string: null
  // padded, not terminated. Both read back whole, with the trailing nulls of a padded one dropped.
  testing::TempDir dir;
  const auto path =
      edited_case(dir,
                  "h.attrs.create(\"note\", np.array(b\"abc\", dtype=\"S8\"))\n"
                  "h.create_dataset(\"text\", data=np.array(b\"0123456789\", dtype=\"S10\"))");
  const auto f = H5File::open_read(path);
  EXPECT_EQ(f.attribute_text("/", "note"), "abc");
  EXPECT_EQ(f.read_text("/text"), "0123456789");
  EXPECT_EQ(f.read_text("/case"), small_case().resolved_toml);
  EXPECT_EQ(f.attribute_text("/", "format"), case_file_format);
}

}  // namespace
}  // namespace bfsph
