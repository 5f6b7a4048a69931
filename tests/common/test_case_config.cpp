#include <gtest/gtest.h>

#include <sstream>

#include "bfsph/case_config.hpp"
#include "bfsph/error.hpp"
#include "temp_dir.hpp"

namespace bfsph {
namespace {

const char* minimal = R"(# a minimal case
[geometry]
bottom = "bed.csv"
x_min = 0.0
x_max = 1.0

[particles]
dx = 0.05

[[fluid]]
type = "level"
level = 0.2
x0 = 0.0
x1 = 0.5
)";

std::string error_of(const std::string& text) {
  testing::TempDir dir;
  dir.write("bed.csv", "0,0\n1,0\n");
  auto file = dir.write("case.toml", text);
  try {
    read_case(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseConfig, ControlCharactersInAStringAreRefusedNamingTheLineAndKey) {
  // They were written raw into case.resolved.toml and case.h5, which the solver then could not
  // parse. Tab and newline stay allowed (a description may use them).
  for (const char* escape : {"\\u0000", "\\u0001", "\\u0007", "\\u001f", "\\u007f", "\\r"}) {
    SCOPED_TRACE(escape);
    const auto e = error_of(std::string(minimal) + "[case]\nname = \"x" + escape + "y\"\n");
    EXPECT_NE(e.find("case.toml:16: case.name holds the control character U+00"), std::string::npos)
        << e;
    const auto g =
        error_of(std::string(minimal) + "[[gauge]]\nname = \"G" + escape + "\"\nx = 0.5\n");
    EXPECT_NE(g.find("case.toml:16: gauge[0].name holds the control character"), std::string::npos)
        << g;
  }
  EXPECT_EQ(error_of(std::string(minimal) + "[case]\ndescription = \"a\\tb\\nc\"\n"), "");
}

TEST(CaseConfig, QuotedTextOfEveryCharacterParsesBackUnchanged) {
  // What the resolved case writes must read back: every byte below 0x80.
  std::string all;
  for (int c = 1; c < 0x80; ++c) all += static_cast<char>(c);
  std::istringstream in("value = " + quote_toml(all) + "\n");
  const auto parsed = toml::parse(in, "quoted");
  EXPECT_EQ(parsed.as_table().at("value").as_string().str, all);
}

TEST(CaseConfig, GaugeNamesAreFileAndColumnNames) {
  // "G,1" broke the gauges.csv header, "a/b" made a plot path under a folder that is not there.
  for (const char* name : {"G,1", "a/b", "../../x", "G 1", "", "G\\n1", "Gé"}) {
    SCOPED_TRACE(name);
    const auto e = error_of(std::string(minimal) + "[[gauge]]\nname = \"" + name + "\"\nx = 0.5\n");
    EXPECT_NE(e.find("case.toml:16: gauge[0].name = \""), std::string::npos) << e;
    EXPECT_NE(e.find("a name may hold only letters, digits, '_', '.' and '-'"), std::string::npos)
        << e;
  }
  EXPECT_EQ(error_of(std::string(minimal) + "[[gauge]]\nname = \"G-1.a_b\"\nx = 0.5\n"), "");
}

TEST(CaseConfig, DeepNestingIsRefusedBeforeParsing) {
  // toml11 recurses once per level: 10^4 nested arrays or 2·10^4 inline tables overflowed the
  // stack (SIGSEGV), as did a --set value of 1.2·10^4 levels.
  const auto error_of_text = [](const std::string& text,
                                const std::vector<std::string>& overrides = {}) -> std::string {
    try {
      parse_case_text(text, "deep.toml", ".", false, overrides);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string arrays = "a = " + std::string(10000, '[') + std::string(10000, ']') + "\n";
  auto e = error_of_text(std::string(minimal) + arrays);
  EXPECT_NE(e.find("deep.toml:15: arrays or inline tables nested deeper than 64 levels"),
            std::string::npos)
      << e.substr(0, 300);
  std::string tables = "a = ";
  for (int k = 0; k < 20000; ++k) tables += "{b=";
  tables += "1" + std::string(20000, '}') + "\n";
  e = error_of_text(std::string(minimal) + tables);
  EXPECT_NE(e.find("deep.toml:15: arrays or inline tables nested deeper"), std::string::npos)
      << e.substr(0, 300);
  e = error_of_text(minimal, {"case.name=" + std::string(12000, '[') + std::string(12000, ']')});
  EXPECT_NE(e.find("--set case.name:1: arrays or inline tables nested deeper"), std::string::npos)
      << e.substr(0, 300);
  EXPECT_LT(e.size(), 200u);
  // Brackets in strings and comments, and table headers, are not nesting.
  e = error_of_text(std::string(minimal) + "[case]\nname = \"" + std::string(100, '[') + "\" # " +
                    std::string(100, '{') + "\n");
  EXPECT_EQ(e.find("nested"), std::string::npos) << e;
}

TEST(CaseConfig, ProbesAreNamedOnceEachAndLieInTheDomain) {
  const auto error_of = [](const std::string& probes) -> std::string {
    try {
      const auto c = parse_case_text(std::string(minimal) + probes, "case.toml", ".", false);
      EXPECT_EQ(c.probes.size(), 1u);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of("[[probe]]\nname = \"P\"\nx = 0.5\ny = 0.1\n"), "");
  EXPECT_NE(error_of("[[probe]]\nname = \"P\"\nx = 0.5\ny = 0.1\n[[probe]]\nname = \"P\"\n"
                     "x = 0.2\ny = 0.1\n")
                .find("probe[1].name \"P\" is repeated"),
            std::string::npos);
  EXPECT_NE(error_of("[[probe]]\nname = \"P\"\nx = 7.0\ny = 0.1\n")
                .find("probe[0].x = 7.0 lies outside [x_min, x_max]"),
            std::string::npos);
  EXPECT_NE(error_of("[[probe]]\nname = \"P\"\nx = 0.5\n").find("y"), std::string::npos);
}

TEST(CaseConfig, ValuesThatWereAcceptedWithoutAWord) {
  const auto error_with = [](const std::vector<std::string>& overrides) -> std::string {
    testing::TempDir dir;
    dir.write("bed.csv", "0,0\n1,0\n");
    try {
      read_case(dir.write("case.toml", minimal), overrides);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  auto e = error_with({"time.dt_min=0.005"});
  EXPECT_NE(e.find("time.dt_initial = 1e-04 must lie in [time.dt_min, time.dt_max] = [0.005,"),
            std::string::npos)
      << e;
  e = error_with({"time.output_interval=1e-6", "time.end=0.05"});
  EXPECT_NE(e.find("time.end / time.output_interval = 50000 snapshots, more than 20000"),
            std::string::npos)
      << e;
  e = error_with({"particles.dx=0.1\n[physics]\nrho=2000"});
  EXPECT_NE(e.find("--set particles.dx=0.1...: the value spans several lines"), std::string::npos)
      << e;
  // The shell ate the quotes: the message said only "not valid TOML".
  e = error_with({"ppe.solver=umfpack"});
  EXPECT_NE(e.find("--set ppe.solver=umfpack: the value is not valid TOML; a string needs quotes "
                   "that the shell keeps: --set 'ppe.solver=\"umfpack\"'"),
            std::string::npos)
      << e;
  EXPECT_EQ(error_with({"ppe.solver=[1,"}).find("quotes"), std::string::npos);
  // Blanks around the key are not part of it.
  EXPECT_EQ(error_with({"particles.dx = 0.1"}), "");
  EXPECT_EQ(error_with({" particles.dx=0.1"}), "");
}

TEST(CaseConfig, FillsDefaults) {
  testing::TempDir dir;
  dir.write("bed.csv", "0,0\n1,0\n");
  const auto c = read_case(dir.write("case.toml", minimal));
  EXPECT_DOUBLE_EQ(c.particles.dx, 0.05);
  EXPECT_DOUBLE_EQ(c.particles.h_over_dx, 1.5);
  EXPECT_EQ(c.particles.kernel, "wendland_c2");
  EXPECT_DOUBLE_EQ(c.support_radius(), 0.15);
  EXPECT_EQ(c.physics.wall, "free_slip");
  EXPECT_EQ(c.ppe.solver, "bicgstab_amg");
  EXPECT_EQ(c.ppe.amg_reuse_steps, 4);
  ASSERT_EQ(c.fluid.size(), 1u);
  EXPECT_DOUBLE_EQ(*c.fluid[0].level, 0.2);
  EXPECT_EQ(c.geometry.bottom, dir.path() / "bed.csv");
}

TEST(CaseConfig, ResolvedTomlReadsBackToTheSameCase) {
  testing::TempDir dir;
  dir.write("bed.csv", "0,0\n1,0\n");
  const auto c = read_case(dir.write("case.toml", minimal));
  const auto text = resolved_toml(c);
  auto again = parse_case_text(text, "resolved", dir.path(), true);
  again.source = c.source;
  EXPECT_EQ(resolved_toml(again), text);
}

TEST(CaseConfig, UnknownKeyNamesKeyFileAndLine) {
  std::string text = minimal;
  text.insert(text.find("dx = 0.05"), "spacing = 0.05\n");
  const auto msg = error_of(text);
  EXPECT_NE(msg.find("case.toml:8"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key particles.spacing"), std::string::npos) << msg;
}

TEST(CaseConfig, UnknownSectionIsAnError) {
  const auto msg = error_of(std::string(minimal) + "[solver]\nx = 1\n");
  EXPECT_NE(msg.find("unknown section or key \"solver\""), std::string::npos) << msg;
}

TEST(CaseConfig, OutOfRangeValueNamesKeyAndRange) {
  std::string text = minimal;
  text.replace(text.find("dx = 0.05"), 9, "dx = -0.05");
  const auto msg = error_of(text);
  EXPECT_NE(msg.find("case.toml:8: particles.dx = -0.05 is out of range"), std::string::npos)
      << msg;
}

TEST(CaseConfig, MistypedValueIsAnError) {
  std::string text = minimal;
  text.replace(text.find("dx = 0.05"), 9, "dx = \"0.05\"");
  const auto msg = error_of(text);
  EXPECT_NE(msg.find("particles.dx must be a number"), std::string::npos) << msg;
}

TEST(CaseConfig, BadChoiceListsTheChoices) {
  const auto msg = error_of(std::string(minimal) + "[ppe]\nsolver = \"cg\"\n");
  EXPECT_NE(msg.find("ppe.solver = \"cg\" is not one of bicgstab_ilu0 | bicgstab_amg | "
                     "bicgstab_ilut | bicgstab_diagonal | umfpack"),
            std::string::npos)
      << msg;
}

TEST(CaseConfig, MissingRequiredKeyIsNamed) {
  std::string text = minimal;
  text.erase(text.find("x_max = 1.0"), 12);
  const auto msg = error_of(text);
  EXPECT_NE(msg.find("missing required key geometry.x_max"), std::string::npos) << msg;
}

TEST(CaseConfig, SpacingMustDivideTheDomain) {
  std::string text = minimal;
  text.replace(text.find("dx = 0.05"), 9, "dx = 0.03");
  const auto msg = error_of(text);
  EXPECT_NE(msg.find("particles.dx = 0.03 does not divide"), std::string::npos) << msg;
}

TEST(CaseConfig, LevelRegionNeedsItsKeys) {
  std::string text = minimal;
  text.erase(text.find("level = 0.2"), 12);
  const auto msg = error_of(text);
  EXPECT_NE(msg.find("fluid[0] of type \"level\" needs level, x0 and x1"), std::string::npos)
      << msg;
}

TEST(CaseConfig, MissingBedFileIsNamed) {
  std::string text = minimal;
  text.replace(text.find("bed.csv"), 7, "nowhere.csv");
  const auto msg = error_of(text);
  EXPECT_NE(msg.find("case.toml:3: geometry.bottom = \"nowhere.csv\": no such file"),
            std::string::npos)
      << msg;
}

TEST(CaseConfig, SyntaxErrorIsReported) {
  const auto msg = error_of("[geometry\nbottom = 1\n");
  EXPECT_NE(msg.find("TOML syntax error"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;  // one line, as every message
}

TEST(CaseConfig, ReferenceMustNameADeclaredGauge) {
  testing::TempDir dir;
  const auto msg =
      error_of(std::string(minimal) + "[[reference]]\ngauge = \"G1\"\nfile = \"bed.csv\"\n");
  EXPECT_NE(msg.find("reference[0].gauge = \"G1\" names no declared [[gauge]]"), std::string::npos)
      << msg;
}

}  // namespace
}  // namespace bfsph

namespace bfsph {
namespace {

TEST(CaseConfig, PlotTimesAreReadAndCheckedAndWrittenBack) {
  testing::TempDir dir;
  dir.write("bed.csv", "0,0\n1,0\n");
  const auto c = read_case(dir.write(
      "case.toml", std::string(minimal) + "[[plot]]\ntime = 1.5\n[[plot]]\ntime = 0.25\n"));
  ASSERT_EQ(c.plots.size(), 2u);
  EXPECT_DOUBLE_EQ(c.plots[0].time, 1.5);
  EXPECT_DOUBLE_EQ(c.plots[1].time, 0.25);
  EXPECT_NE(resolved_toml(c).find("[[plot]]\ntime = 0.25"), std::string::npos);
  const auto negative = error_of(std::string(minimal) + "[[plot]]\ntime = -1.0\n");
  EXPECT_NE(negative.find("plot[0].time"), std::string::npos) << negative;
  const auto missing = error_of(std::string(minimal) + "[[plot]]\n");
  EXPECT_NE(missing.find("time"), std::string::npos) << missing;
}

TEST(CaseConfig, ALidAndNoFreeSurfaceGoTogether) {
  const std::string closed = std::string(minimal) + "[free_surface]\ndetection = \"none\"\n";
  // A lid needs detection = "none" and a height; "none" needs a lid; a lid velocity needs a lid.
  const auto with_geometry = [](const std::string& extra, const std::string& tail) {
    std::string text = minimal;
    text.replace(text.find("x_max = 1.0\n"), 12, "x_max = 1.0\n" + extra);
    return text + tail;
  };
  const std::string none = "[free_surface]\ndetection = \"none\"\n";
  EXPECT_NE(error_of(with_geometry("lid = true\nheight = 1.0\n", "")).find("detection"),
            std::string::npos);
  EXPECT_NE(error_of(closed).find("geometry.lid = true"), std::string::npos);
  EXPECT_NE(error_of(with_geometry("lid = true\n", none)).find("height"), std::string::npos);
  EXPECT_NE(error_of(std::string(minimal) + "[physics]\nlid_velocity = 1.0\n").find("lid"),
            std::string::npos);
  EXPECT_EQ(error_of(with_geometry("lid = true\nheight = 1.0\n",
                                   none + "[physics]\nlid_velocity = 1.0\n")),
            "");
}

TEST(CaseConfig, OverridesReplaceKeysAndAreValidated) {
  testing::TempDir dir;
  dir.write("bed.csv", "0,0\n1,0\n");
  const auto file = dir.write("case.toml", minimal);
  const auto c = read_case(file, {"particles.dx=0.025", "ppe.solver=\"umfpack\""});
  EXPECT_DOUBLE_EQ(c.particles.dx, 0.025);
  EXPECT_EQ(c.ppe.solver, "umfpack");
  try {
    read_case(file, {"particles.spacing=0.1"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set particles.spacing=0.1: unknown key"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_case(file, {"particles.dx=abc"}), InputError);
  EXPECT_THROW(read_case(file, {"dx=0.1"}), InputError);
}

}  // namespace
}  // namespace bfsph
