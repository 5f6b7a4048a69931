#include <gmsh.h>
#include <gtest/gtest.h>

#include <cmath>

#include "bed_profile.hpp"
#include "bed_smoothing.hpp"
#include "bfsph/error.hpp"
#include "temp_dir.hpp"

namespace bfsph {
namespace {

std::string error_of(const std::string& name, const std::string& text) {
  testing::TempDir dir;
  try {
    read_bed_profile(dir.write(name, text), "bottom", 0.01);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BedTable, ReadsHeaderCommentsAndSeparators) {
  testing::TempDir dir;
  auto p = read_bed_profile(
      dir.write("bed.csv", "# survey 2026\nx;z\n0;0.5 # first\n\n1.5\t0.25\n3 , 0\n+4,-1e-1\n"),
      "bottom", 0.01);
  ASSERT_EQ(p.x.size(), 4u);
  EXPECT_DOUBLE_EQ(p.x[1], 1.5);
  EXPECT_DOUBLE_EQ(p.z[1], 0.25);
  EXPECT_DOUBLE_EQ(p.z[3], -0.1);
  EXPECT_NE(p.origin[1].find("bed.csv:5"), std::string::npos);
}

TEST(BedTable, MalformedLineNamesFileAndLine) {
  const auto msg = error_of("bed.csv", "x,z\n0,0\n1,abc\n2,0\n");
  EXPECT_NE(msg.find("bed.csv:3: expected two numbers"), std::string::npos) << msg;
}

TEST(BedTable, MissingValueIsMalformed) {
  const auto msg = error_of("bed.csv", "0,0\n1\n2,0\n");
  EXPECT_NE(msg.find("bed.csv:2: expected two numbers"), std::string::npos) << msg;
}

TEST(BedTable, NonFiniteValueIsRejected) {
  const auto msg = error_of("bed.csv", "0,0\n1,nan\n2,0\n");
  EXPECT_NE(msg.find("bed.csv:2: non-finite value"), std::string::npos) << msg;
  EXPECT_NE(error_of("bed.csv", "0,0\n1,inf\n").find("non-finite"), std::string::npos);
}

TEST(BedTable, ALeadingByteOrderMarkIsStripped) {
  // A spreadsheet's "CSV UTF-8": the mark made the first line unparsable, which was then dropped
  // as the header (3 points of 4, silently), or blamed the coverage.
  testing::TempDir dir;
  auto p = read_bed_profile(dir.write("bed.csv", "\xEF\xBB\xBF-0.5,0.2\n0,0\n0.5,0.05\n1,0\n"),
                            "bottom", 0.01);
  ASSERT_EQ(p.x.size(), 4u);
  EXPECT_DOUBLE_EQ(p.x[0], -0.5);
  p = read_bed_profile(dir.write("header.csv", "\xEF\xBB\xBFx,z\n0,0\n1,0\n"), "bottom", 0.01);
  EXPECT_EQ(p.x.size(), 2u);
}

TEST(BedTable, ExtraFieldsAreRefusedNotIgnored) {
  // Decimal commas with ';' between the columns: "0,0;0,3" read as (0, 0), a flat bed.
  auto msg = error_of("bed.csv", "x;z\n0,0;0,0\n1,0;0,3\n2,0;0,0\n");
  EXPECT_NE(msg.find("bed.csv:2: expected two numbers"), std::string::npos) << msg;
  EXPECT_NE(msg.find("4 fields; decimal commas are not read"), std::string::npos) << msg;
  msg = error_of("bed.csv", "0,0\n0.5,0 m\n1,0\n");
  EXPECT_NE(msg.find("bed.csv:2: expected two numbers"), std::string::npos) << msg;
  msg = error_of("bed.csv", "x,z,note\n0,0,a\n1,0,b\n");
  EXPECT_NE(msg.find("bed.csv:2: expected two numbers"), std::string::npos) << msg;
}

TEST(BedTable, AFirstLineWithANumberIsDataNotAHeader) {
  // Only names make a header: a first line holding a number was dropped when its first field
  // was not one.
  const auto msg = error_of("bed.csv", "x,0.2\n0,0\n0.5,0.05\n1,0\n");
  EXPECT_NE(msg.find("bed.csv:1: expected two numbers"), std::string::npos) << msg;
}

TEST(BedTable, NeedsTwoPoints) {
  const auto msg = error_of("bed.csv", "x,z\n0,0\n");
  EXPECT_NE(msg.find("at least two points, found 1"), std::string::npos) << msg;
}

TEST(BedTable, OverhangNamesTheFirstOffendingPoint) {
  const auto msg = error_of("bed.csv", "0,0\n1,0.1\n0.9,0.3\n2,0\n");
  EXPECT_NE(msg.find("bed.csv:3: the bed is not a function of x (an overhang)"), std::string::npos)
      << msg;
  const auto vertical = error_of("bed.csv", "0,0\n1,0.1\n1,0.3\n2,0\n");
  EXPECT_NE(vertical.find("bed.csv:3: the bed is not a function of x (a vertical segment)"),
            std::string::npos)
      << vertical;
}

TEST(BedTable, UnsupportedExtension) {
  const auto msg = error_of("bed.xlsx", "0,0\n1,0\n");
  EXPECT_NE(msg.find("unsupported bed file extension \".xlsx\""), std::string::npos) << msg;
}

const char* sill_csv = "x,z\n0,0\n2.5,0\n3,0.4\n3.5,0\n6,0\n";

std::string sill_geo(const std::string& group) {
  return "Point(1) = {0, 0, 0};\nPoint(2) = {2.5, 0, 0};\nPoint(3) = {3, 0.4, 0};\n"
         "Point(4) = {3.5, 0, 0};\nPoint(5) = {6, 0, 0};\nPoint(6) = {6, 1, 0};\n"
         "Point(7) = {0, 1, 0};\n"
         "Line(1) = {1, 2};\nLine(2) = {3, 2};\nLine(3) = {3, 4};\nLine(4) = {4, 5};\n"
         "Line(5) = {5, 6};\nLine(6) = {6, 7};\nLine(7) = {7, 1};\n" +
         group;
}

void expect_same_bed(const BedProfile& a, const BedProfile& b, double smoothing) {
  const auto sa = fit_bed(a, smoothing, -0.1, 6.1, 0.01);
  const auto sb = fit_bed(b, smoothing, -0.1, 6.1, 0.01);
  for (double x = 0; x <= 6; x += 0.0137) {
    EXPECT_NEAR(sa(x).h, sb(x).h, 1e-10) << x;
    EXPECT_NEAR(sa(x).dh, sb(x).dh, 1e-8) << x;
  }
}

TEST(BedCad, GeoModelGivesTheSameBedAsTheCsv) {
  testing::TempDir dir;
  const auto csv = read_bed_profile(dir.write("bed.csv", sill_csv), "bottom", 0.01);
  // Line 2 is drawn right to left on purpose: curves are oriented and ordered by the importer.
  const auto geo = read_bed_profile(
      dir.write("bed.geo", sill_geo("Physical Curve(\"bottom\") = {1, 2, 3, 4};\n")), "bottom",
      0.01);
  EXPECT_EQ(geo.x.size(), csv.x.size());
  expect_same_bed(csv, geo, 0.2);
  expect_same_bed(csv, geo, 0.0);
}

TEST(BedCad, WithoutTheGroupTheLowerEnvelopeIsTheBed) {
  testing::TempDir dir;
  const auto csv = read_bed_profile(dir.write("bed.csv", sill_csv), "bottom", 0.01);
  const auto geo = read_bed_profile(dir.write("bed.geo", sill_geo("")), "bottom", 0.01);
  expect_same_bed(csv, geo, 0.2);
}

TEST(BedCad, AModelInTheXzPlaneIsRefused) {
  // z up and y = 0 everywhere: read as y over x, a flat bed, silently.
  const auto msg =
      error_of("xz.geo",
               "Point(1) = {0, 0, 0};\nPoint(2) = {1, 0, 0.05};\nPoint(3) = {2, 0, 0};\n"
               "Line(1) = {1, 2};\nLine(2) = {2, 3};\nPhysical Curve(\"bottom\") = {1, 2};\n");
  EXPECT_NE(msg.find("xz.geo: the model lies in the x-z plane (y = 0 everywhere, z from 0 to "
                     "0.05 m)"),
            std::string::npos)
      << msg;
}

TEST(BedCad, AGapBetweenTheBedsCurvesIsRefused) {
  // Joined by a straight line before, silently.
  const auto msg =
      error_of("gap.geo",
               "Point(1) = {0, 0, 0};\nPoint(2) = {1, 0, 0};\nPoint(3) = {1.2, 0, 0};\n"
               "Point(4) = {2, 0, 0};\nLine(1) = {1, 2};\nLine(2) = {3, 4};\n"
               "Physical Curve(\"bottom\") = {1, 2};\n");
  EXPECT_NE(msg.find("gap.geo: curve 1 ends at (1, 0) but the next one, curve 2, begins at "
                     "(1.2, 0): the bed has a gap there"),
            std::string::npos)
      << msg;
}

TEST(BedCad, PhysicalCurvesOfOtherNamesAreNotTheBed) {
  // A model whose only group is "bed" fell back to the lower envelope of every curve.
  const auto msg = error_of("bed.geo", sill_geo("Physical Curve(\"bed\") = {1, 2, 3, 4};\n"));
  EXPECT_NE(msg.find("bed.geo: the model's physical curves are \"bed\", none is \"bottom\" "
                     "(geometry.bottom_group)"),
            std::string::npos)
      << msg;
}

TEST(BedCad, CurvedCadCurveIsSampledDensely) {
  testing::TempDir dir;
  // A circular arc bump of radius 1 centred at (1, -0.8): the bed is y = sqrt(1 - (x-1)^2) - 0.8.
  const auto geo = read_bed_profile(
      dir.write("arc.geo",
                "SetFactory(\"OpenCASCADE\");\nPoint(1) = {0, 0, 0};\nPoint(2) = {0.4, 0, 0};\n"
                "Point(3) = {1, -0.8, 0};\nPoint(4) = {1.6, 0, 0};\nPoint(5) = {2, 0, 0};\n"
                "Line(1) = {1, 2};\nCircle(2) = {2, 3, 4};\nLine(3) = {4, 5};\n"
                "Physical Curve(\"bottom\") = {1, 2, 3};\n"),
      "bottom", 0.005);
  EXPECT_GT(geo.x.size(), 200u);
  for (std::size_t k = 0; k < geo.x.size(); ++k) {
    const double x = geo.x[k];
    const double exact = (x > 0.4 && x < 1.6) ? std::sqrt(1 - (x - 1) * (x - 1)) - 0.8 : 0.0;
    EXPECT_NEAR(geo.z[k], exact, 1e-9) << x;
  }
}

TEST(BedCad, MeshAndOpenCascadeFilesGiveTheSameBed) {
  // A .msh (discrete curves, chained from line elements) and a .brep (OpenCASCADE) of the sill,
  // both made from the .geo with gmsh itself, must give the CSV's bed.
  testing::TempDir dir;
  const auto csv = read_bed_profile(dir.write("bed.csv", sill_csv), "bottom", 0.01);
  const auto geo = dir.write("bed.geo", sill_geo("Physical Curve(\"bottom\") = {1, 2, 3, 4};\n"));
  const auto occ =
      dir.write("occ.geo",
                "SetFactory(\"OpenCASCADE\");\nPoint(1) = {0, 0, 0};\nPoint(2) = {2.5, 0, 0};\n"
                "Point(3) = {3, 0.4, 0};\nPoint(4) = {3.5, 0, 0};\nPoint(5) = {6, 0, 0};\n"
                "Line(1) = {1, 2};\nLine(2) = {2, 3};\nLine(3) = {3, 4};\nLine(4) = {4, 5};\n");
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::open(geo.string());
  gmsh::model::mesh::generate(1);
  gmsh::write((dir.path() / "bed.msh").string());
  gmsh::clear();
  gmsh::open(occ.string());
  gmsh::write((dir.path() / "bed.brep").string());
  gmsh::finalize();
  const auto msh = read_bed_profile(dir.path() / "bed.msh", "bottom", 0.01);
  const auto brep = read_bed_profile(dir.path() / "bed.brep", "bottom", 0.01);
  expect_same_bed(csv, msh, 0.2);
  expect_same_bed(csv, brep, 0.2);
}

TEST(BedCad, UnreadableModelIsAClearError) {
  const auto msg = error_of("bad.geo", "Point(1) = {0, 0, 0;\nthis is not gmsh\n");
  EXPECT_NE(msg.find("bad.geo"), std::string::npos) << msg;
  EXPECT_FALSE(msg.empty());
}

// A .geo is a script gmsh runs. One that includes itself was followed until gmsh ran out of
// file handles ("Unable to open file", 1.8 s; D15 of the adversarial round two), and one with a
// SystemCall ran its command when the case was preprocessed.
TEST(BedCad, AnIncludeCycleIsNamedWithItsFileAndLine) {
  testing::TempDir dir;
  dir.write("a.geo", "// the sill, in two files\nInclude \"b.geo\";\n");
  dir.write("b.geo", sill_geo("") + "Include \"a.geo\";\n");
  try {
    read_bed_profile(dir.path() / "a.geo", "bottom", 0.01);
    FAIL() << "an Include cycle was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.geo:15: Include \"a.geo\" makes a cycle (a.geo -> "
                                         "b.geo -> a.geo)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NE(error_of("self.geo", "Include \"self.geo\";\n").find("self.geo:1: Include"),
            std::string::npos);
  EXPECT_NE(error_of("m.geo", "Include \"missing.geo\";\n")
                .find("m.geo:1: Include \"missing.geo\": no such file"),
            std::string::npos);
}

TEST(BedCad, AModelInSeveralFilesIsRead) {
  testing::TempDir dir;
  dir.write("parts/points.geo", "Point(1) = {0, 0, 0};\nPoint(2) = {2.5, 0, 0};\n");
  dir.write("parts/more.geo",
            "Include \"points.geo\"; /* Include \"more.geo\" */\nPoint(3) = {3, 0.4, 0};\n");
  const auto main = dir.write(
      "bed.geo",
      "Include \"parts/more.geo\";\nPrintf(\"the sill > %g m\", 0.4);\nPoint(4) = {3.5, 0, 0};\n"
      "Point(5) = {6, 0, 0};\nLine(1) = {1, 2};\nLine(2) = {2, 3};\nLine(3) = {3, 4};\n"
      "Line(4) = {4, 5};\n");
  const auto csv = read_bed_profile(dir.write("bed.csv", sill_csv), "bottom", 0.01);
  expect_same_bed(csv, read_bed_profile(main, "bottom", 0.01), 0.2);
  // A computed name is gmsh's to resolve: it was taken for the string "b" and refused.
  const auto computed = dir.write("computed.geo", "Include StrCat(\"b\", \"ed.geo\");\n");
  expect_same_bed(csv, read_bed_profile(computed, "bottom", 0.01), 0.2);
}

TEST(BedCad, StatementsThatActOutsideTheModelAreRefusedBeforeGmshRunsThem) {
  testing::TempDir dir;
  const auto marker = dir.path() / "ran";
  const std::string bed = sill_geo("");
  for (const std::string& statement :
       {"SystemCall \"touch " + marker.string() + "\";", "Save \"" + marker.string() + "\";",
        "Printf(\"x\") > \"" + marker.string() + "\";", std::string("Exit;")}) {
    SCOPED_TRACE(statement);
    const auto msg = error_of("bed.geo", "Point(9) = {9, 9, 0};\n" + statement + "\n" + bed);
    EXPECT_NE(msg.find("bed.geo:2: "), std::string::npos) << msg;
    EXPECT_NE(msg.find("bfsph reads a bed model only: remove it"), std::string::npos) << msg;
    EXPECT_FALSE(std::filesystem::exists(marker));
  }
  // In a comment or a string it is text, not a statement.
  EXPECT_EQ(error_of("bed.geo", "// SystemCall \"rm\";\nPrintf(\"Exit\");\n" + bed), "");
}

TEST(BedCad, AModelThatNeedsTooManySamplesIsRefusedSayingWhatToChange) {
  // Each curve was clamped to 2e6 samples: silently coarser than asked, and slow for several.
  testing::TempDir dir;
  const auto geo = dir.write("long.geo",
                             "Point(1) = {0, 0, 0};\nPoint(2) = {1000, 5, 0};\n"
                             "Point(3) = {2000, 0, 0};\nSpline(1) = {1, 2, 3};\n");
  try {
    read_bed_profile(geo, "bottom", 1e-4);
    FAIL() << "2e7 samples were taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("long.geo: the model's curves need more than 4e+06 "
                                         "samples at geometry.cad_sample_spacing = 0.0001 m"),
              std::string::npos)
        << e.what();
  }
  EXPECT_GT(read_bed_profile(geo, "bottom", 0.01).x.size(), 199999u);
}

}  // namespace
}  // namespace bfsph
