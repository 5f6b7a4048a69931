#include <gtest/gtest.h>

#include <fstream>

#include "bfsph/case_file.hpp"
#include "bfsph/error.hpp"
#include "bfsph/h5_file.hpp"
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

}  // namespace
}  // namespace bfsph
