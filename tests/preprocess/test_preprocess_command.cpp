// Regression tests that run the real `bfsph-preprocess` command: every case of the library, and
// every kind of bad input (one clear message, non-zero exit, nothing written).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <array>
#include <cstdio>
#include <fstream>

#include "bfsph/case_config.hpp"
#include "bfsph/case_file.hpp"
#include "run_command.hpp"
#include "temp_dir.hpp"

namespace bfsph {
namespace {

using Run = testing::CommandRun;

Run run_preprocess(const std::filesystem::path& case_file, const std::filesystem::path& out) {
  return testing::run_command(std::string(BFSPH_PREPROCESS) + " " + testing::quoted(case_file) +
                              " -o " + testing::quoted(out));
}

class LibraryCase : public ::testing::TestWithParam<std::string> {};

TEST_P(LibraryCase, PreprocessesAndReadsBack) {
  testing::TempDir dir;
  const auto case_file = std::filesystem::path(BFSPH_GEOMETRIES) / GetParam() / "case.toml";
  const auto out = dir.path() / "out";
  const auto r = run_preprocess(case_file, out);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"case.h5", "case.resolved.toml", "bottom.csv", "initial.vtu"})
    EXPECT_TRUE(std::filesystem::is_regular_file(out / f)) << f;
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(out), {}), 4);

  const auto data = read_case_file(out / "case.h5");
  const auto& pa = data.particles;
  EXPECT_GT(pa.count(ParticleKind::fluid), 500u);
  for (std::size_t i = 0; i < pa.size(); ++i)
    if (pa.kind[i] == 0) {
      EXPECT_GT(pa.zeta[i], 0.0);
    }
  // The stored case is the resolved one and parses again.
  const auto config = parse_case_text(data.resolved_toml, "case.h5:/case", out, false);
  EXPECT_EQ(config.info.name, GetParam());
  EXPECT_GT(config.particles.wall_layers, 0);

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((out / "initial.vtu").c_str());
  reader->Update();
  auto* grid = reader->GetOutput();
  ASSERT_EQ(grid->GetNumberOfPoints(), static_cast<vtkIdType>(pa.size()));
  ASSERT_NE(grid->GetPointData()->GetArray("zeta"), nullptr);
  double xyz[3];
  grid->GetPoint(0, xyz);
  EXPECT_NEAR(xyz[1], pa.zeta[0] + data.bottom.value(pa.xi[0]), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Geometries, LibraryCase,
                         ::testing::Values("cadam_bump", "soares_frazao_2007", "dam_break_flat",
                                           "still_water_bump", "steep_bump", "lee_wet_dry",
                                           "noisy_bathymetry", "dam_break_overturning",
                                           "cadam_long"));

struct BadInput {
  const char* name;
  const char* bed_file;
  const char* bed;
  const char* case_toml;  // "%BED%" is replaced by the bed file name
  const char* message;
};

const char* good_case =
    "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = 1.0\n[particles]\ndx = 0.05\n"
    "[[fluid]]\ntype = \"level\"\nlevel = 0.3\nx0 = 0.0\nx1 = 0.5\n";

const BadInput bad_inputs[] = {
    {"missing_bed", "bed.csv", nullptr, good_case,
     "case.toml:2: geometry.bottom = \"bed.csv\": no such file"},
    {"unsupported_extension", "bed.shp", "0,0\n1,0\n", good_case,
     "unsupported bed file extension \".shp\""},
    {"malformed_line", "bed.csv", "x,z\n0,0\n0.5;;0\n1,0\n", good_case,
     "bed.csv:3: expected two numbers"},
    {"nan", "bed.csv", "0,0\n0.5,NaN\n1,0\n", good_case, "bed.csv:2: non-finite value"},
    {"one_point", "bed.csv", "0,0\n", good_case, "at least two points, found 1"},
    {"overhang", "bed.csv", "0,0\n0.6,0.1\n0.5,0.2\n1,0\n", good_case,
     "bed.csv:3: the bed is not a function of x (an overhang)"},
    {"short_bed", "bed.csv", "0,0\n0.8,0\n", good_case,
     "the bed covers x in [0, 0.8] but the domain is [0, 1]"},
    {"steep_bed", "bed.csv", "0,0\n0.5,0.9\n1,0\n", good_case, "above geometry.max_slope = 1"},
    {"empty_water", "bed.csv", "0,0\n1,0\n",
     "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = 1.0\n[particles]\ndx = 0.05\n"
     "[[fluid]]\ntype = \"level\"\nlevel = -0.3\nx0 = 0.0\nx1 = 0.5\n",
     "fluid[0]: the water region is empty"},
    {"no_particle", "bed.csv", "0,0\n1,0\n",
     "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = 1.0\n[particles]\ndx = 0.05\n"
     "[[fluid]]\ntype = \"level\"\nlevel = 0.01\nx0 = 0.0\nx1 = 0.5\n",
     "particles.dx = 0.05 leaves no fluid particle"},
    {"unknown_key", "bed.csv", "0,0\n1,0\n",
     "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = 1.0\n[particles]\ndx = 0.05\nrho = "
     "1000\n"
     "[[fluid]]\ntype = \"level\"\nlevel = 0.3\nx0 = 0.0\nx1 = 0.5\n",
     "case.toml:7: unknown key particles.rho"},
    {"mistyped_key", "bed.csv", "0,0\n1,0\n",
     "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = \"1.0\"\n[particles]\ndx = 0.05\n"
     "[[fluid]]\ntype = \"level\"\nlevel = 0.3\nx0 = 0.0\nx1 = 0.5\n",
     "case.toml:4: geometry.x_max must be a number"},
    {"bad_cad", "bed.geo", "Point(1) = {0, 0, 0;\n", good_case, "bed.geo"},
    {"negative_guard", "bed.csv", "0,0\n1,0\n",
     "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = 1.0\n[particles]\ndx = 0.05\n"
     "[guard]\nenergy_gain = -0.5\n"
     "[[fluid]]\ntype = \"level\"\nlevel = 0.3\nx0 = 0.0\nx1 = 0.5\n",
     "case.toml:8: guard.energy_gain = -0.5 is out of range [0.0, 1e+06]"},
    // Bed points closer than the smallest normal double made the spline non-finite: SIGFPE in
    // CGAL, past a slope check that NaN passed.
    {"subnormal_spacing", "bed.csv", "x,z\n0,0\n1e-310,0\n1,0\n", good_case,
     "bed.csv:3: the bed point x = 1e-310 lies 1e-310 m from the previous one, closer than 1e-9"},
    {"smallest_spacing", "bed.csv", "x,z\n0,0\n4.9e-324,0\n1,0\n", good_case,
     "bed.csv:3: the bed point x = 4.94066e-324 lies"},
    // A malformed reference file was found by the postprocess only, after the solve.
    {"malformed_reference", "bed.csv", "0,0\n1,0\n",
     "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = 1.0\n[particles]\ndx = 0.05\n"
     "[[fluid]]\ntype = \"level\"\nlevel = 0.3\nx0 = 0.0\nx1 = 0.5\n[[gauge]]\nname = "
     "\"G1\"\nx = 0.5\n[[reference]]\nquantity = \"gauge_depth\"\ngauge = \"G1\"\nfile = "
     "\"bed.csv\"\n",
     "bed.csv:1: expected the header \"t_s,depth_m\""},
    {"malformed_cavity_reference", "bed.csv", "0,0\n1,0\n",
     "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = 1.0\n[particles]\ndx = 0.05\n"
     "[[fluid]]\ntype = \"level\"\nlevel = 0.3\nx0 = 0.0\nx1 = 0.5\n[[reference]]\nquantity = "
     "\"cavity_u\"\nfile = \"bed.csv\"\n",
     "bed.csv:1: expected a header starting with \"y\""},
    // Water above the side walls was held by nothing but the position clamp, and above a lid it
    // was dropped without a word.
    {"water_above_the_walls", "bed.csv", "0,0\n1,0\n",
     "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = 1.0\nheight = 0.2\n[particles]\n"
     "dx = 0.05\n[[fluid]]\ntype = \"level\"\nlevel = 0.3\nx0 = 0.0\nx1 = 0.5\n",
     "the water reaches 0.3 m above the bed (at x = 0.025 m), above geometry.height = 0.2 m, the "
     "top of the side walls"},
    {"water_above_the_lid", "bed.csv", "0,0\n1,0\n",
     "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = 1.0\nheight = 0.2\nlid = true\n"
     "[particles]\ndx = 0.05\n[free_surface]\ndetection = \"none\"\n[[fluid]]\ntype = "
     "\"level\"\nlevel = 0.3\nx0 = 0.0\nx1 = 0.5\n",
     "above geometry.height = 0.2 m, the top of the domain, where the lid is"},
    // An unbounded particle count: the polygon grew the preprocessor past 4 GB, dx = 1e-6 asked
    // for 10^11 particles. Refused before the water regions are built.
    {"huge_polygon", "bed.csv", "0,0\n1,0\n",
     "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = 1.0\n[particles]\ndx = 0.05\n"
     "[[fluid]]\ntype = \"polygon\"\npoints = [[-1e12, -1e12], [1e12, -1e12], [1e12, 1e12], "
     "[-1e12, 1e12]]\n",
     "particles (water area up to 1e+12 m2 at particles.dx = 0.05 m, and the bed's wall layers) "
     "exceed particles.max_count = 50000000"},
    {"tiny_dx", "bed.csv", "0,0\n1,0\n",
     "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = 1.0\n[particles]\ndx = 1e-6\n"
     "[[fluid]]\ntype = \"level\"\nlevel = 0.3\nx0 = 0.0\nx1 = 0.5\n",
     "about 1.5e+11 particles"},
    {"over_the_raised_limit", "bed.csv", "0,0\n1,0\n",
     "[geometry]\nbottom = \"%BED%\"\nx_min = 0.0\nx_max = 1.0\n[particles]\ndx = 0.05\n"
     "max_count = 50\n[[fluid]]\ntype = \"level\"\nlevel = 0.3\nx0 = 0.0\nx1 = 0.5\n",
     "exceed particles.max_count = 50;"},
};

void PrintTo(const BadInput& bad, std::ostream* os) {
  *os << bad.name;
}

class BadInputCase : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputCase, FailsWithOneClearMessageAndWritesNothing) {
  const auto& bad = GetParam();
  testing::TempDir dir;
  if (bad.bed) dir.write(bad.bed_file, bad.bed);
  std::string text = bad.case_toml;
  text.replace(text.find("%BED%"), 5, bad.bed_file);
  const auto case_file = dir.write("case.toml", text);
  const auto out = dir.path() / "out";
  const auto r = run_preprocess(case_file, out);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(bad.message), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << "partial output left in " << out;
}

INSTANTIATE_TEST_SUITE_P(Preprocess, BadInputCase, ::testing::ValuesIn(bad_inputs),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(PreprocessCommand, AFinelySampledWaterRegionNeedsNoStackInProportionToItsSize) {
  // smoothing_length = 1e-4 samples the bed every 12.5 um: a water polygon of 4·10^4 vertices.
  // Its area was summed in lazy-exact numbers, a DAG as deep as the polygon whose destructor
  // recursed once per vertex: SIGSEGV at ~2.6·10^5 vertices on an 8 MB stack (a 1 400 m reach at
  // dx = 0.02), here on a 1 MB one. The sum must take the same stack at any size.
  testing::TempDir dir;
  dir.write("bed.csv", "x,z\n0,0\n1,0\n");
  std::string text = good_case;
  text.replace(text.find("%BED%"), 5, "bed.csv");
  const auto case_file = dir.write("case.toml", text);
  const auto out = dir.path() / "out";
  const auto r = testing::run_command(
      "bash -c \"ulimit -s 1024; exec " + std::string(BFSPH_PREPROCESS) + " " +
      testing::quoted(case_file) + " --set geometry.smoothing_length=1e-4 -o " +
      testing::quoted(out) + "\"");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("water: area 0.15 m2"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::is_regular_file(out / "case.h5"));
}

TEST(PreprocessCommand, WaterTheParticlesDoNotHoldIsAWarning) {
  // A layer 1.4 spacings deep is seeded with one row: without fit_surface (which gives the top row
  // the rest of the depth) it holds 0.05 of its 0.07 m. The preprocessor printed the regions' area
  // and said nothing of the particles' (D8 of the adversarial round two).
  testing::TempDir dir;
  dir.write("bed.csv", "x,z\n0,0\n1,0\n");
  std::string text = good_case;
  text.replace(text.find("%BED%"), 5, "bed.csv");
  const auto case_file = dir.write("case.toml", text);
  const auto resolved = run_preprocess(case_file, dir.path() / "out");
  ASSERT_EQ(resolved.status, 0) << resolved.output;
  EXPECT_EQ(resolved.output.find("warning"), std::string::npos) << resolved.output;
  EXPECT_NE(resolved.output.find("seeded 0.15 m2 (+0.00 %)"), std::string::npos) << resolved.output;
  text.replace(text.find("level = 0.3"), 11, "level = 0.07");
  text.replace(text.find("dx = 0.05\n"), 10, "dx = 0.05\nfit_surface = false\n");
  const auto thin = run_preprocess(dir.write("thin.toml", text), dir.path() / "thin");
  ASSERT_EQ(thin.status, 0) << thin.output;
  EXPECT_NE(
      thin.output.find("warning: the 10 fluid particles hold 0.025 m2 of water, -28.6 % of "
                       "the 0.035 m2 the water regions describe; the regions are not resolved by "
                       "particles.dx = 0.05 (lower it, or set particles.fit_surface)"),
      std::string::npos)
      << thin.output;
}

TEST(PreprocessCommand, AnOutputThatIsAnInputOfTheCaseIsRefused) {
  // -o into the case's own folder replaced the user's bed, named bottom.csv, with the samples
  // table; the next preprocess then read that table as the bed, silently.
  testing::TempDir dir;
  const std::string bed = "x,z\n0,0\n0.5,0.05\n1,0\n";
  dir.write("C/bottom.csv", bed);
  std::string text = good_case;
  text.replace(text.find("%BED%"), 5, "bottom.csv");
  const auto case_file = dir.write("C/case.toml", text);
  const auto r = run_preprocess(case_file, dir.path() / "C");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("C/bottom.csv (geometry.bottom) is an output of bfsph in"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(testing::read_file_bytes(dir.path() / "C" / "bottom.csv"), bed);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "C" / "case.h5"));
  // The case file itself, as the resolved case's name.
  dir.write("D/bed.csv", bed);
  text = good_case;
  text.replace(text.find("%BED%"), 5, "bed.csv");
  const auto resolved = dir.write("D/case.resolved.toml", text);
  const auto r2 = run_preprocess(resolved, dir.path() / "D" / ".");
  EXPECT_EQ(r2.status, 1) << r2.output;
  EXPECT_NE(r2.output.find("case.resolved.toml (the case file) is an output of bfsph"),
            std::string::npos)
      << r2.output;
  EXPECT_EQ(testing::read_file_bytes(resolved), text);
  // The case's folder as OUT is fine when nothing clashes.
  const auto r3 = run_preprocess(dir.path() / "D" / "case.resolved.toml", dir.path() / "D" / "out");
  EXPECT_EQ(r3.status, 0) << r3.output;
  dir.write("D/case.toml", text);
  const auto r4 = run_preprocess(dir.path() / "D" / "case.toml", dir.path() / "D");
  EXPECT_EQ(r4.status, 0) << r4.output;
  EXPECT_EQ(testing::read_file_bytes(dir.path() / "D" / "bed.csv"), bed);
}

TEST(PreprocessCommand, AFolderOrAFifoAsAnInputIsNamedAndDoesNotHang) {
  // A FIFO without a writer as the case file blocked the preprocessor for ever; a folder as the
  // bed was "no such file".
  testing::TempDir dir;
  ASSERT_EQ(testing::run_command("mkfifo " + testing::quoted(dir.path() / "fifo.toml")).status, 0);
  const auto r = testing::run_command("timeout 20 " + std::string(BFSPH_PREPROCESS) + " " +
                                      testing::quoted(dir.path() / "fifo.toml") + " -o " +
                                      testing::quoted(dir.path() / "out"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("fifo.toml: is not a regular file"), std::string::npos) << r.output;
  std::filesystem::create_directories(dir.path() / "bed.csv");
  std::string text = good_case;
  text.replace(text.find("%BED%"), 5, "bed.csv");
  const auto r2 = run_preprocess(dir.write("case.toml", text), dir.path() / "out");
  EXPECT_EQ(r2.status, 1) << r2.output;
  EXPECT_NE(r2.output.find("geometry.bottom = \"bed.csv\": is not a regular file"),
            std::string::npos)
      << r2.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));
}

TEST(PreprocessCommand, MissingCaseFileIsAnError) {
  testing::TempDir dir;
  const auto r = run_preprocess(dir.path() / "nope.toml", dir.path() / "out");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("nope.toml"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));
}

}  // namespace
}  // namespace bfsph
