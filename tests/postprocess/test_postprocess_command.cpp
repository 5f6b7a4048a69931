// Runs the real commands: preprocess + solve a short still-water case with gauges, then
// bfsph-postprocess, and reads every output back. Also the bad-input contract: one clear message,
// exit 1, nothing written.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "bfsph/case_file.hpp"
#include "bfsph/run_folder.hpp"
#include "run_command.hpp"
#include "temp_dir.hpp"

namespace bfsph {
namespace {

namespace fs = std::filesystem;
using CommandResult = testing::CommandRun;
using testing::quoted;
const auto run = testing::run_command;

constexpr double level = 0.3, dx = 0.02;
const std::vector<std::pair<std::string, double>> gauges = {{"G_flat", 0.4}, {"G_crest", 1.0}};

// still_water_bump (0.3 m over a 0.1 m bump), 0.2 s, snapshots every 0.1 s, two gauges and a
// made-up measurement for the flat one: depth 0.31 m at t = 0.05 and 0.15 s.
std::string case_text() {
  std::string text =
      "[case]\nname = \"still_water_gauges\"\n"
      "[geometry]\nbottom = \"" +
      std::string(BFSPH_GEOMETRIES) +
      "/still_water_bump/bed.csv\"\nx_min = 0.0\nx_max = 2.0\nheight = 0.5\n"
      "[particles]\ndx = 0.02\n"
      "[time]\nend = 0.2\noutput_interval = 0.1\n"
      "[[fluid]]\ntype = \"level\"\nlevel = 0.3\nx0 = 0.0\nx1 = 2.0\n";
  for (const auto& [name, x] : gauges)
    text += "[[gauge]]\nname = \"" + name + "\"\nx = " + std::to_string(x) + "\n";
  text += "[[reference]]\nquantity = \"gauge_depth\"\ngauge = \"G_flat\"\nfile = \"ref.csv\"\n";
  // Particle plots at two of the three snapshots, and one after the run's end (warned, skipped).
  text += "[[plot]]\ntime = 0.09\n[[plot]]\ntime = 0.2\n[[plot]]\ntime = 5.0\n";
  return text;
}

// Preprocess + solve into `out` (a few seconds); returns the commands' output on failure.
CommandResult make_run(const testing::TempDir& dir, const fs::path& out, bool solve) {
  dir.write("ref.csv", "t_s,depth_m\n0.15,0.31\n0.05,0.31\n");
  const auto case_file = dir.write("case.toml", case_text());
  auto r = run(std::string(BFSPH_PREPROCESS) + " " + quoted(case_file) + " -o " + quoted(out));
  if (r.status != 0 || !solve) return r;
  return run(std::string(BFSPH_SOLVE) + " " + quoted(out) + " --quiet");
}

void check_vtk(const fs::path& out) {
  const auto snapshots = list_snapshots(out);
  ASSERT_EQ(snapshots.size(), 3u);
  const auto bed = read_case_file(out / "case.h5").bottom;
  const auto pvd = testing::read_file_bytes(out / "particles.pvd");
  for (const auto& snap : snapshots) {
    const auto s = read_snapshot(snap);
    const auto number = snap.stem().string().substr(5);
    const auto vtu = out / "vtk" / ("particles_" + number + ".vtu");
    ASSERT_TRUE(fs::exists(vtu)) << vtu;
    EXPECT_NE(pvd.find("file=\"vtk/particles_" + number + ".vtu\""), std::string::npos) << pvd;
    std::ostringstream time;
    time << "timestep=\"" << s.time << "\"";
    EXPECT_NE(pvd.find(time.str()), std::string::npos) << pvd;
    // The bed is part 1 at every time, so ParaView shows it with the particles.
    EXPECT_NE(pvd.find(time.str() + " group=\"\" part=\"1\" file=\"vtk/bottom.vtp\""),
              std::string::npos)
        << pvd;

    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(vtu.c_str());
    reader->Update();
    auto* grid = reader->GetOutput();
    ASSERT_EQ(grid->GetNumberOfPoints(), static_cast<vtkIdType>(s.size()));
    auto* pd = grid->GetPointData();
    for (const char* name :
         {"velocity", "pressure", "kind", "free_surface", "xi", "zeta", "id", "volume"})
      ASSERT_NE(pd->GetArray(name), nullptr) << name;
    EXPECT_EQ(pd->GetArray("velocity")->GetNumberOfComponents(), 3);
    auto* xi = pd->GetArray("xi");
    auto* zeta = pd->GetArray("zeta");
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
      double p[3];
      grid->GetPoint(i, p);
      ASSERT_NEAR(p[0], xi->GetTuple1(i), 1e-6);
      ASSERT_NEAR(p[1], zeta->GetTuple1(i) + bed.value(xi->GetTuple1(i)), 1e-5) << i;
    }
  }
  vtkNew<vtkXMLPolyDataReader> bottom;
  bottom->SetFileName((out / "vtk" / "bottom.vtp").c_str());
  bottom->Update();
  EXPECT_GT(bottom->GetOutput()->GetNumberOfPoints(), 10);
  EXPECT_EQ(bottom->GetOutput()->GetNumberOfLines(), 1);
}

void check_gauges(const fs::path& out) {
  const auto bed = read_case_file(out / "case.h5").bottom;
  std::ifstream csv(out / "gauges.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "t_s,G_flat_depth_m,G_flat_top_m,G_flat_level_m,G_crest_depth_m,G_crest_top_m,"
            "G_crest_level_m");
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::stringstream ss(line);
    std::string field;
    std::getline(ss, field, ',');
    for (const auto& [name, x] : gauges)
      for (const char* definition : {"depth (vol)", "top"}) {
        std::getline(ss, field, ',');
        // Within dx/2 is the contract. The solver keeps still water (nearly) exact; both gauges
        // stand where the bed is flat or level (the crest), and there both definitions are exact.
        EXPECT_NEAR(std::stod(field), level - bed.value(x), 0.5 * dx)
            << name << " " << definition << ": " << line;
        EXPECT_NEAR(std::stod(field), level - bed.value(x), 1e-3)
            << name << " " << definition << ": " << line;
        if (std::string(definition) == "top") {
          // The level: the still water's surface, whatever the bed below.
          std::getline(ss, field, ',');
          EXPECT_NEAR(std::stod(field), level, 1e-3) << name << " level: " << line;
        }
      }
  }
  EXPECT_EQ(rows, list_snapshots(out).size());
}

// surface.csv: every snapshot's profile at the stations x_min + k dx, one block per time; over
// still water the level is the still level at every station but the two beside the walls (half a
// strip there is wall).
void check_surface(const fs::path& out) {
  std::ifstream csv(out / "surface.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t_s,x_m,depth_m,level_m");
  std::size_t rows = 0, blocks = 1;
  while (std::getline(csv, line)) {
    if (line.empty()) {
      ++blocks;
      continue;
    }
    ++rows;
    double t, x, depth, surface;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &x, &depth, &surface), 4) << line;
    if (x > 1.5 * dx && x < 2.0 - 1.5 * dx) {
      EXPECT_NEAR(surface, level, 1e-3) << line;
    }
  }
  EXPECT_EQ(blocks, list_snapshots(out).size());
  EXPECT_EQ(rows, blocks * 99);  // 2 m at dx = 0.02: 100 columns, 99 stations between them
}

void check_summary(const fs::path& out) {
  const auto json = testing::read_file_bytes(out / "summary.json");
  for (const char* key :
       {"\"fluid_particles\"", "\"steps\"", "\"wall_seconds\"", "\"particle_steps_per_second\"",
        "\"ppe_solve_share\"", "\"volume_drift\"", "\"relative_change\": 0",
        "\"status\": \"completed\"", "\"rmse_m\"", "\"rmse_top_m\"",
        "\"depth_definition\": \"vol\"", "\"gauge_depth_note\"", "\"arrival_sim_s\"",
        "\"arrival_exp_s\"", "\"G_crest\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  // The solver's own peak memory, carried over from run.h5 (a real number, not null).
  const auto peak = json.find("\"peak_rss_bytes\": ");
  ASSERT_NE(peak, std::string::npos) << json;
  EXPECT_GT(std::stod(json.substr(peak + 18)), 1e6) << json;
  // The made-up measurement is 1 cm above the still-water depth of the flat gauge, by either
  // definition.
  for (const std::string key : {"\"rmse_m\": ", "\"rmse_top_m\": "}) {
    const auto at = json.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    EXPECT_NEAR(std::stod(json.substr(at + key.size())), 0.01, 2e-3) << key << json;
  }
  EXPECT_NE(json.find("\"reference_points\": 2"), std::string::npos) << json;
}

void check_plots(const fs::path& out) {
  const auto plots = out / "plots";
  std::vector<std::string> names = {"gauge_G_flat", "gauge_G_crest", "particles_000001",
                                    "particles_000002", "surface"};
  EXPECT_FALSE(fs::exists(plots / "particles_000000.png")) << "no [[plot]] asked for t = 0";
  for (const auto& name : names) {
    const auto png = testing::read_file_bytes(plots / (name + ".png"));
    ASSERT_GT(png.size(), 1000u) << name;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
    // Whole: the trailer the postprocess checks before renaming a picture into place.
    EXPECT_EQ(png.substr(png.size() - 8), std::string("IEND\xae\x42\x60\x82", 8)) << name;
    EXPECT_TRUE(fs::exists(plots / (name + ".gp"))) << name;
    // Names are text: "G_flat" must not print "G" with "flat" as a subscript.
    std::istringstream script(testing::read_file_bytes(plots / (name + ".gp")));
    for (std::string line; std::getline(script, line);) {
      if (line.find("title \"") != std::string::npos && line.find("_") != std::string::npos) {
        EXPECT_NE(line.find("noenhanced"), std::string::npos) << name << ": " << line;
      }
    }
    EXPECT_TRUE(fs::exists(plots / (name + ".dat"))) << name;
  }
  EXPECT_TRUE(fs::exists(plots / "gauge_G_flat_ref0.dat"));
  EXPECT_TRUE(fs::exists(plots / "gauge_G_flat_top.dat"));  // the top depth, drawn dashed
  for (const auto& entry : fs::directory_iterator(plots))
    EXPECT_NE(entry.path().filename().string()[0], '.') << "temporary file left: " << entry.path();
}

// One test for the whole pipeline: ctest runs every test in its own process, and the solve is
// the expensive part.
TEST(PostprocessCommand, ReadsBackEveryOutputOfAStillWaterRun) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  const auto made = make_run(dir, out, true);
  ASSERT_EQ(made.status, 0) << made.output;
  const auto first = run(std::string(BFSPH_POSTPROCESS) + " " + quoted(out));
  ASSERT_EQ(first.status, 0) << first.output;
  {
    SCOPED_TRACE("vtk");
    check_vtk(out);
  }
  {
    SCOPED_TRACE("gauges");
    check_gauges(out);
  }
  {
    SCOPED_TRACE("surface");
    check_surface(out);
  }
  {
    SCOPED_TRACE("summary");
    check_summary(out);
  }
  if (system("command -v gnuplot >/dev/null 2>&1") == 0) {
    SCOPED_TRACE("plots");
    check_plots(out);
    EXPECT_NE(first.output.find("no particle plot at t = 5 s: the snapshots end at 0.2 s"),
              std::string::npos)
        << first.output;
  }
  // Make-friendly: a second run rewrites no .vtu whose snapshot is older.
  const auto second =
      run(std::string(BFSPH_POSTPROCESS) + " " + quoted(out) + " --plot-times 0.1 --no-plots");
  ASSERT_EQ(second.status, 0) << second.output;
  EXPECT_NE(second.output.find("0 .vtu written, 3 up to date"), std::string::npos) << second.output;
}

// The pid of a process that has just ended (not reused within the test, in practice).
pid_t ended_process() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

TEST(PostprocessCommand, TemporariesOfAKilledWriterAreRemovedAndALiveOnesKept) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  const auto made = make_run(dir, out, true);
  ASSERT_EQ(made.status, 0) << made.output;
  const auto dead = std::to_string(ended_process()), alive = std::to_string(getpid());
  fs::create_directories(out / "vtk");
  fs::create_directories(out / "plots");
  const std::vector<fs::path> left = {out / "vtk" / (".particles_000001.vtu.tmp" + dead),
                                      out / (".summary.json.tmp" + dead),
                                      out / "plots" / (".gauge_G_flat.png.tmp" + dead)};
  const auto running = out / (".gauges.csv.tmp" + alive);  // a postprocess still writing it
  for (const auto& p : left) std::ofstream(p) << "half";
  std::ofstream(running) << "half";
  const auto r = run(std::string(BFSPH_POSTPROCESS) + " " + quoted(out) + " --no-plots");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("removed 3 temporary file(s) left by a stage killed while writing"),
            std::string::npos)
      << r.output;
  for (const auto& p : left) EXPECT_FALSE(fs::exists(p)) << p;
  EXPECT_TRUE(fs::exists(running));
}

TEST(PostprocessCommand, APictureTheDiskTookOnlyPartOfStopsThePostprocess) {
  // gnuplot on a full disk exits 0 and says nothing; its PNG ends early. Stand in for it with a
  // gnuplot that writes only a PNG's signature: the postprocess must stop with one error naming
  // the picture (exit 2) and never rename the cut picture into place.
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  const auto made = make_run(dir, out, true);
  ASSERT_EQ(made.status, 0) << made.output;
  const auto fake = dir.write("bin/gnuplot",
                              "#!/bin/sh\n"
                              "f=$(printf '%s' \"$2\" | sed \"s/^outfile='\\(.*\\)'$/\\1/\")\n"
                              "printf '\\211PNG\\r\\n\\032\\n' > \"$f\"\n");
  fs::permissions(fake, fs::perms::owner_all);
  const auto r = run("PATH=" + quoted(fake.parent_path()) + ":\"$PATH\" " +
                     std::string(BFSPH_POSTPROCESS) + " " + quoted(out));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("error: " + (out / "plots").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(".png: the picture is incomplete (disk full?)"), std::string::npos)
      << r.output;
  std::size_t errors = 0;
  for (auto at = r.output.find("error:"); at != std::string::npos;
       at = r.output.find("error:", at + 1))
    ++errors;
  EXPECT_EQ(errors, 1u) << r.output;
  EXPECT_EQ(r.output.find("warning:"), std::string::npos) << r.output;
  for (const auto& entry : fs::directory_iterator(out / "plots")) {
    EXPECT_NE(entry.path().extension(), ".png") << entry.path();
    EXPECT_NE(entry.path().filename().string()[0], '.') << "temporary file left: " << entry.path();
  }
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.push_back(e.path().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(PostprocessCommand, TruncatedCaseFileFailsAndWritesNothing) {
  testing::TempDir dir;
  const auto good = dir.path() / "good", bad = dir.path() / "run";
  const auto made = make_run(dir, good, false);
  ASSERT_EQ(made.status, 0) << made.output;
  fs::create_directories(bad / "snapshots");
  const auto full = testing::read_file_bytes(good / "case.h5");
  std::ofstream(bad / "case.h5", std::ios::binary) << full.substr(0, full.size() / 2);
  const auto before = listing(bad);
  const auto r = run(std::string(BFSPH_POSTPROCESS) + " " + quoted(bad));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((bad / "case.h5").string()), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_EQ(listing(bad), before);
}

// A probe added to a finished run's case: preprocessing again keeps the run (probes are not part
// of its identity) and the postprocess alone fills probes.csv. Still water: at rest, hydrostatic.
TEST(PostprocessCommand, AProbeAddedToAFinishedRunIsFilledWithoutASolve) {
  testing::TempDir dir;
  const auto out = dir.path() / "run";
  ASSERT_EQ(make_run(dir, out, true).status, 0);
  const auto snapshots = testing::read_file_bytes(snapshot_path(out, 2));
  const auto case_file =
      dir.write("case.toml", case_text() +
                                 "[[probe]]\nname = \"P_mid\"\nx = 0.5\ny = 0.15\n"
                                 "[[probe]]\nname = \"P_air\"\nx = 0.5\ny = 0.45\n");
  const auto pre =
      run(std::string(BFSPH_PREPROCESS) + " " + quoted(case_file) + " -o " + quoted(out));
  ASSERT_EQ(pre.status, 0) << pre.output;
  EXPECT_NE(pre.output.find("kept the results of the run"), std::string::npos) << pre.output;
  const auto post = run(std::string(BFSPH_POSTPROCESS) + " " + quoted(out) + " --no-plots");
  ASSERT_EQ(post.status, 0) << post.output;
  EXPECT_EQ(testing::read_file_bytes(snapshot_path(out, 2)), snapshots);
  std::ifstream csv(out / "probes.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t_s,P_mid_u_m_s,P_mid_v_m_s,P_mid_p_pa,P_air_u_m_s,P_air_v_m_s,P_air_p_pa");
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    double t, u, v, p;
    char air[64];
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%63s", &t, &u, &v, &p, air), 5) << line;
    EXPECT_LT(std::hypot(u, v), 1e-6) << line;
    // The t = 0 snapshot is written before the first pressure solve: p = 0 there.
    if (t > 0) {
      EXPECT_NEAR(p, 1000 * 9.81 * (level - 0.15), 0.01 * 1000 * 9.81 * level) << line;
    }
    EXPECT_EQ(std::string(air), "nan,nan,nan") << "above the water: dry";
  }
  EXPECT_EQ(rows, 3u);
}

TEST(PostprocessErrors, AFolderThatWasNeverSolvedIsRefusedAndGetsNothing) {
  testing::TempDir dir;
  const auto out = dir.path() / "run";
  ASSERT_EQ(make_run(dir, out, false).status, 0);
  const auto before = listing(out);
  const auto r = run(std::string(BFSPH_POSTPROCESS) + " " + quoted(out));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(out.string() + ": not solved yet (no run.h5); run bfsph-solve"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(listing(out), before);
}

TEST(PostprocessErrors, MissingFolderOrCaseFile) {
  testing::TempDir dir;
  auto r = run(std::string(BFSPH_POSTPROCESS) + " " + quoted(dir.path() / "nope"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("nope: no such run folder"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "nope"));
  r = run(std::string(BFSPH_POSTPROCESS) + " " + quoted(dir.path()));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("case.h5: no such file"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

}  // namespace
}  // namespace bfsph
