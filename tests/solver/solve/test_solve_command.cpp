// Regression tests that run the real `bfsph-preprocess` and `bfsph-solve` commands on shrunk cases:
// still water stays at rest, a dam break moves, a restart continues bit for bit, every blow-up
// cause is named, bad inputs fail cleanly, and SIGTERM leaves a checkpoint to restart from.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <numeric>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "bfsph/case_file.hpp"
#include "bfsph/h5_file.hpp"
#include "bfsph/run_folder.hpp"
#include "io/phase_timers.hpp"
#include "run_command.hpp"
#include "temp_dir.hpp"

namespace bfsph::solver {
namespace {

namespace fs = std::filesystem;
using Run = testing::CommandRun;
using testing::quoted;
using testing::run_command;

Run preprocess(const fs::path& case_file, const fs::path& out,
               const std::vector<std::string>& sets = {}) {
  std::string cmd = std::string(BFSPH_PREPROCESS) + " " + quoted(case_file);
  for (const auto& s : sets) cmd += " --set '" + s + "'";
  return run_command(cmd + " -o " + quoted(out));
}

Run solve(const fs::path& out, const std::string& args = "--quiet --threads 1") {
  return run_command(std::string(BFSPH_SOLVE) + " " + quoted(out) + " " + args);
}

fs::path library_case(const std::string& name) {
  return fs::path(BFSPH_GEOMETRIES) / name / "case.toml";
}

std::string run_status(const fs::path& out) {
  return H5File::open_read(run_file_path(out)).attribute_text("/", "status");
}

std::string solve_log(const fs::path& out) {
  std::ifstream log(out / "solve.log");
  return {std::istreambuf_iterator<char>(log), {}};
}

// A monitor's series from run.h5 ("energy/relative_change", "devices/collisions", ...).
std::vector<double> monitor(const fs::path& out, const std::string& series) {
  return H5File::open_read(run_file_path(out)).read_doubles("/monitors/" + series);
}

// How often a device of the scheme acted over the run (run.h5 /monitors/devices).
long device_count(const fs::path& out, const std::string& device) {
  const auto per_step = monitor(out, "devices/" + device);
  return std::lround(std::accumulate(per_step.begin(), per_step.end(), 0.0));
}

// Every snapshot must read back; returns them in output order.
std::vector<Snapshot> read_all_snapshots(const fs::path& out) {
  std::vector<Snapshot> snaps;
  for (const auto& p : list_snapshots(out)) {
    try {
      snaps.push_back(read_snapshot(p));
    } catch (const std::exception& e) {
      ADD_FAILURE() << p << " does not read back: " << e.what();
    }
  }
  return snaps;
}

// The fluid particle nearest (x, y) of the seeding.
std::size_t fluid_particle_near(const CaseData& data, double x, double y) {
  const auto& pa = data.particles;
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    if (pa.kind[i] != 0) continue;
    const double d = std::hypot(pa.xi[i] - x, pa.zeta[i] - y);
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

// Nothing half-written is left next to the results (temporary names begin with '.').
void expect_no_temporary_files(const fs::path& out) {
  for (const auto& dir : {out, snapshot_dir(out)}) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir))
      EXPECT_NE(e.path().filename().string().front(), '.') << "temporary file left: " << e.path();
  }
}

// Exact equality, reported compactly: how many entries differ and the first one.
template <class T>
void expect_equal(const std::vector<T>& a, const std::vector<T>& b, const std::string& what) {
  if (a.size() != b.size()) {
    ADD_FAILURE() << what << ": " << a.size() << " vs " << b.size() << " entries";
    return;
  }
  std::size_t differ = 0, first = 0;
  for (std::size_t i = a.size(); i-- > 0;)
    if (!(a[i] == b[i]) && !(a[i] != a[i] && b[i] != b[i])) ++differ, first = i;
  if (differ > 0)
    ADD_FAILURE() << what << ": " << differ << " of " << a.size() << " entries differ, first at ["
                  << first << "]: " << std::setprecision(17) << a[first] << " vs " << b[first];
}

void expect_identical(const Snapshot& a, const Snapshot& b, const std::string& what) {
  EXPECT_EQ(a.time, b.time) << what;
  EXPECT_EQ(a.step, b.step) << what;
  expect_equal(a.id, b.id, what + ": id");
  expect_equal(a.xi, b.xi, what + ": xi");
  expect_equal(a.zeta, b.zeta, what + ": zeta");
  expect_equal(a.x, b.x, what + ": x");
  expect_equal(a.y, b.y, what + ": y");
  expect_equal(a.u, b.u, what + ": u");
  expect_equal(a.v, b.v, what + ": v");
  expect_equal(a.p, b.p, what + ": p");
  expect_equal(a.free_surface, b.free_surface, what + ": free_surface");
}

// ---- 1. still water stays at rest --------------------------------------------------------------

void expect_still_water_at_rest(const fs::path& out, double depth, std::size_t snapshots) {
  const double rho = 1000, g = 9.81;
  const double speed_bound = 1e-6 * std::sqrt(g * depth);
  const double pressure_bound = 1e-4 * rho * g * depth;
  const auto snaps = read_all_snapshots(out);
  ASSERT_EQ(snaps.size(), snapshots);
  for (const auto& s : snaps) {
    ASSERT_GT(s.size(), 0u);
    double max_speed = 0, max_dp = 0, min_zeta = std::numeric_limits<double>::infinity();
    std::size_t worst_speed = 0, worst_p = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double speed = std::hypot(s.u[i], s.v[i]);
      const double dp = std::abs(s.p[i] - rho * g * (depth - s.y[i]));
      if (speed > max_speed) max_speed = speed, worst_speed = i;
      if (dp > max_dp) max_dp = dp, worst_p = i;
      min_zeta = std::min(min_zeta, s.zeta[i]);
    }
    EXPECT_LT(max_speed, speed_bound)
        << "t = " << s.time << ": particle id " << s.id[worst_speed]
        << " at x = " << s.x[worst_speed] << ", y = " << s.y[worst_speed] << " moves at "
        << max_speed << " m/s";
    // The t = 0 snapshot shows the seeding's pressure (p = 0 from the preprocessor), not a
    // solved one; from the first step on the pressure must be hydrostatic.
    if (s.step > 0) {
      EXPECT_LT(max_dp, pressure_bound)
          << "t = " << s.time << ": particle id " << s.id[worst_p] << " at x = " << s.x[worst_p]
          << ", y = " << s.y[worst_p] << " has p = " << s.p[worst_p] << " Pa, hydrostatic "
          << rho * g * (depth - s.y[worst_p]) << " Pa";
    }
    EXPECT_GT(min_zeta, 0.0) << "t = " << s.time << ": a particle reached the bed";
  }
}

TEST(SolveCommand, StillWaterOverTheBumpStaysAtRest) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  const auto pre = preprocess(library_case("still_water_bump"), out,
                              {"time.end=1.0", "time.output_interval=0.1"});
  ASSERT_EQ(pre.status, 0) << pre.output;
  const auto r = solve(out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(run_status(out), "completed");
  expect_still_water_at_rest(out, 0.3, 11);
}

// Kinetic + potential energy of a snapshot's fluid, with each particle's volume from case.h5.
double mechanical_energy(const Snapshot& s, const CaseData& data) {
  const double rho = 1000, g = 9.81;
  std::vector<std::pair<std::int64_t, double>> volume;
  for (std::size_t i = 0; i < data.particles.size(); ++i)
    if (data.particles.kind[i] == 0)
      volume.emplace_back(data.particles.id[i], data.particles.volume[i]);
  std::sort(volume.begin(), volume.end());
  double e = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto it = std::lower_bound(volume.begin(), volume.end(), std::make_pair(s.id[i], -1.0));
    e += rho * it->second * (0.5 * (s.u[i] * s.u[i] + s.v[i] * s.v[i]) + g * s.y[i]);
  }
  return e;
}

// Issue #24's test of the pressure step at rest: two minutes of still water over the bump, every
// snapshot at rest to 1e-6 √(gH), its energy within 1e-6 of E(0). With the surface condition of
// the step's start (free_surface.level = "current") a surface wave on the flanks grows from
// round-off to 0.3 √(gH) by 16 s (docs/decisions.md).
TEST(SolveCommand, StillWaterOverTheBumpStaysAtRestForTwoMinutes) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  const auto pre =
      preprocess(library_case("still_water_bump"), out, {"time.end=120", "time.output_interval=2"});
  ASSERT_EQ(pre.status, 0) << pre.output;
  const auto r = solve(out);
  ASSERT_EQ(r.status, 0) << r.output;
  expect_still_water_at_rest(out, 0.3, 61);
  const auto data = read_case_file(out / "case.h5");
  const auto snaps = read_all_snapshots(out);
  ASSERT_FALSE(snaps.empty());
  const double e0 = mechanical_energy(snaps.front(), data);
  for (const auto& s : snaps)
    EXPECT_LT(std::abs(mechanical_energy(s, data) - e0), 1e-6 * e0) << "t = " << s.time;
}

// a = 0 at rest: the momentum surface pressure is the hydrostatic one there.
TEST(SolveCommand, StillWaterOverTheBumpStaysAtRestWithTheMomentumSurfacePressure) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  const auto pre = preprocess(
      library_case("still_water_bump"), out,
      {"time.end=1.0", "time.output_interval=0.1", "free_surface.pressure=\"momentum\""});
  ASSERT_EQ(pre.status, 0) << pre.output;
  const auto r = solve(out);
  ASSERT_EQ(r.status, 0) << r.output;
  expect_still_water_at_rest(out, 0.3, 11);
}

TEST(SolveCommand, StillWaterOverAFlatBedStaysAtRest) {
  testing::TempDir dir;
  dir.write("case/bed.csv", "0.0, 0.0\n1.0, 0.0\n");
  const auto case_file =
      dir.write("case/case.toml",
                "[case]\nname = \"still_water_flat\"\n"
                "[geometry]\nbottom = \"bed.csv\"\nx_min = 0.0\nx_max = 1.0\n"
                "height = 0.5\n"
                "[particles]\ndx = 0.02\n"
                "[time]\nend = 1.0\noutput_interval = 0.1\n"
                "[[fluid]]\ntype = \"level\"\nlevel = 0.3\nx0 = 0.0\nx1 = 1.0\n");
  const auto out = dir.path() / "out";
  const auto pre = preprocess(case_file, out);
  ASSERT_EQ(pre.status, 0) << pre.output;
  const auto r = solve(out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(run_status(out), "completed");
  expect_still_water_at_rest(out, 0.3, 11);
}

// ---- 2. a dam break moves its front ------------------------------------------------------------

// The largest (E − E(0))/E(0) in percent over the run's steps, as the guard checked it.
double logged_energy_max_percent(const fs::path& out) {
  const auto e = monitor(out, "energy/relative_change");
  EXPECT_FALSE(e.empty());
  return e.empty() ? 0.0 : 100 * *std::max_element(e.begin(), e.end());
}

// The collapse of the column (to 0.15 s, before the impact on the far wall): a hydrostatic
// Dirichlet value under the falling top surface pushes on it, and the run gains energy.
TEST(SolveCommand, MomentumSurfacePressureTakesMostOfTheCollapseEnergyGainAway) {
  testing::TempDir dir;
  double gain[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const auto out = dir.path() / (k ? "momentum" : "hydrostatic");
    const auto pre = preprocess(
        library_case("dam_break_flat"), out,
        {"particles.dx=0.0073", "time.end=0.15", "time.output_interval=0.05",
         k ? "free_surface.pressure=\"momentum\"" : "free_surface.pressure=\"hydrostatic\""});
    ASSERT_EQ(pre.status, 0) << pre.output;
    const auto r = solve(out);
    ASSERT_EQ(r.status, 0) << r.output;
    gain[k] = logged_energy_max_percent(out);
  }
  EXPECT_GT(gain[0], 0.5) << "the hydrostatic value no longer gains: the test has lost its point";
  EXPECT_LT(gain[1], 0.5 * gain[0]);
}

const std::vector<std::string> small_dam_break{"particles.dx=0.0073", "time.end=0.06",
                                               "time.output_interval=0.01"};

TEST(SolveCommand, ShortFlatDamBreakMovesItsFront) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  const auto pre = preprocess(library_case("dam_break_flat"), out, small_dam_break);
  ASSERT_EQ(pre.status, 0) << pre.output;
  const auto r = solve(out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(run_status(out), "completed");
  const auto snaps = read_all_snapshots(out);
  ASSERT_EQ(snaps.size(), 7u);  // end / interval + 1
  for (std::size_t k = 0; k < snaps.size(); ++k) EXPECT_NEAR(snaps[k].time, 0.01 * k, 1e-12) << k;
  const auto front = [](const Snapshot& s) { return *std::max_element(s.x.begin(), s.x.end()); };
  EXPECT_LT(front(snaps.front()), 0.146);
  EXPECT_GT(front(snaps.back()), 0.146 + 0.005) << "the front has not moved";
  for (const auto& s : snaps)
    for (std::size_t i = 0; i < s.size(); ++i) {
      ASSERT_TRUE(std::isfinite(s.u[i]) && std::isfinite(s.v[i]) && std::isfinite(s.p[i]));
      ASSERT_GT(s.zeta[i], 0.0) << "t = " << s.time << " id " << s.id[i];
    }
  expect_no_temporary_files(out);
  // What produced the run: the version and commit --version prints, in run.h5.
  const auto version = testing::run_command(std::string(BFSPH_SOLVE) + " --version");
  ASSERT_EQ(version.status, 0) << version.output;
  const auto file = H5File::open_read(run_file_path(out));
  const auto commit = file.attribute_text("/", "bfsph_commit");
  EXPECT_TRUE(std::regex_match(commit, std::regex("[0-9a-f]{40}(-dirty)?|unknown"))) << commit;
  EXPECT_EQ(version.output, "bfsph-solve " + file.attribute_text("/", "bfsph_version") +
                                " (commit " + commit + ")\n");
  EXPECT_EQ(read_process_records(out).at(0).commit, commit);
}

// OpenMP's default was every core of the machine: a batch job given one core ran two threads on it.
TEST(SolveCommand, ThreadsDefaultToTheCoresTheProcessMayRunOn) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_EQ(preprocess(library_case("dam_break_flat"), out, small_dam_break).status, 0);
  const auto r = run_command("taskset -c 0 " + std::string(BFSPH_SOLVE) + " " + quoted(out) +
                             " --quiet --max-steps 2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(H5File::open_read(run_file_path(out)).attribute_int("/", "threads"), 1);
}

// ---- 3. restart reproduces an uninterrupted run ------------------------------------------------

void expect_same_state(const SolverState& a, const SolverState& b) {
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.next_output_time, b.next_output_time);
  EXPECT_EQ(a.output_index, b.output_index);
  expect_equal(a.particles.id, b.particles.id, "checkpoint: id");
  expect_equal(a.particles.kind, b.particles.kind, "checkpoint: kind");
  expect_equal(a.particles.xi, b.particles.xi, "checkpoint: xi");
  expect_equal(a.particles.zeta, b.particles.zeta, "checkpoint: zeta");
  expect_equal(a.particles.u, b.particles.u, "checkpoint: u");
  expect_equal(a.particles.v, b.particles.v, "checkpoint: v");
  expect_equal(a.particles.p, b.particles.p, "checkpoint: p");
  expect_equal(a.particles.volume, b.particles.volume, "checkpoint: volume");
  expect_equal(a.free_surface, b.free_surface, "checkpoint: free_surface");
}

// The fluid particles of OUT/case.h5 in reverse order among the fluid slots (walls stay).
void reverse_fluid_order(const fs::path& out) {
  auto data = read_case_file(out / "case.h5");
  auto& pa = data.particles;
  std::vector<std::size_t> fluid;
  for (std::size_t i = 0; i < pa.size(); ++i)
    if (pa.kind[i] == 0) fluid.push_back(i);
  const auto seeded = pa;
  for (std::size_t k = 0; k < fluid.size(); ++k) {
    const auto from = fluid[fluid.size() - 1 - k], to = fluid[k];
    pa.id[to] = seeded.id[from];
    pa.xi[to] = seeded.xi[from];
    pa.zeta[to] = seeded.zeta[from];
    pa.u[to] = seeded.u[from];
    pa.v[to] = seeded.v[from];
    pa.p[to] = seeded.p[from];
    pa.volume[to] = seeded.volume[from];
  }
  write_case_file(out / "case.h5", data);
}

// With and without particle shifting (the shifting step reads the last step's maximum speed), and
// with particles.reorder_interval on a case whose fluid comes in reverse order: the checkpoint then
// holds another order than case.h5, and the restart must match its particles to the seeding's;
// and with pair collisions made frequent (a collision distance near dx: hundreds in 15 steps);
// and with a multigrid hierarchy kept for 4 steps, stopped between two builds: the checkpoint then
// holds the state before the last build, and the restart redoes the steps since; and with the
// momentum surface pressure, which reads the last step's acceleration from the checkpoint.
enum class RestartVariant { plain, shifting, reordering, collisions, multigrid, momentum };
class Restart : public ::testing::TestWithParam<RestartVariant> {};

TEST_P(Restart, ReproducesAnUninterruptedRunBitForBit) {
  testing::TempDir dir;
  const auto a = dir.path() / "a", b = dir.path() / "b";
  const auto variant = GetParam();
  std::vector<std::string> sets{
      "particles.dx=0.0073", "time.end=0.04", "time.output_interval=0.01",
      std::string("shifting.enabled=") + (variant == RestartVariant::plain ? "false" : "true")};
  if (variant == RestartVariant::reordering) sets.push_back("particles.reorder_interval=3");
  if (variant == RestartVariant::collisions) sets.push_back("collision.distance=0.95");
  if (variant == RestartVariant::momentum) sets.push_back("free_surface.pressure=\"momentum\"");
  if (variant == RestartVariant::multigrid) {
    sets.push_back("ppe.solver=\"bicgstab_amg\"");
    sets.push_back("ppe.amg_reuse_steps=4");
  } else {
    sets.push_back("ppe.amg_reuse_steps=1");  // every step a restart point
  }
  ASSERT_EQ(preprocess(library_case("dam_break_flat"), a, sets).status, 0);
  ASSERT_EQ(preprocess(library_case("dam_break_flat"), b, sets).status, 0);
  if (variant == RestartVariant::reordering) {
    reverse_fluid_order(a);
    reverse_fluid_order(b);
  }

  const auto ra = solve(a);
  ASSERT_EQ(ra.status, 0) << ra.output;
  const auto steps_a = H5File::open_read(run_file_path(a)).attribute_int("/", "steps");
  ASSERT_GT(steps_a, 4);
  if (variant == RestartVariant::collisions) {
    EXPECT_GT(device_count(a, "collisions"), 10) << "the variant must exercise the collisions";
  }
  const std::int64_t k = steps_a / 2;  // stop mid-run, off an output time

  const auto rb1 = solve(b, "--quiet --threads 1 --max-steps " + std::to_string(k));
  ASSERT_EQ(rb1.status, 0) << rb1.output;
  ASSERT_TRUE(fs::is_regular_file(checkpoint_path(b)));
  EXPECT_EQ(run_status(b), "stopped after --max-steps");
  const auto stopped = read_checkpoint(checkpoint_path(b));
  if (variant == RestartVariant::multigrid) {
    EXPECT_LT(stopped.step, k) << "the variant must stop between two hierarchy builds";
    EXPECT_GT(stopped.step, k - 4);
  } else {
    EXPECT_EQ(stopped.step, k);
  }
  const auto before_restart = list_snapshots(b).size();
  ASSERT_GE(before_restart, 1u);

  const auto rb2 = solve(b, "--quiet --threads 1 --restart");
  ASSERT_EQ(rb2.status, 0) << rb2.output;
  EXPECT_EQ(run_status(b), "completed");
  {
    // run.h5 times the restart alone: its step count must be the restart's, not the run's.
    const auto run_b = H5File::open_read(run_file_path(b));
    EXPECT_EQ(run_b.attribute_int("/", "steps"), steps_a);
    EXPECT_EQ(run_b.attribute_int("/", "process_steps"), steps_a - stopped.step);
    EXPECT_EQ(run_b.attribute_int("/", "process_threads"), 1);
  }

  const auto snaps_a = read_all_snapshots(a), snaps_b = read_all_snapshots(b);
  ASSERT_EQ(snaps_a.size(), 5u);
  ASSERT_EQ(snaps_b.size(), snaps_a.size());
  for (std::size_t i = 0; i < snaps_a.size(); ++i)
    expect_identical(snaps_a[i], snaps_b[i],
                     "snapshot " + std::to_string(i) +
                         (i >= before_restart ? " (after the restart)" : " (before the restart)"));
  expect_same_state(read_checkpoint(checkpoint_path(a)), read_checkpoint(checkpoint_path(b)));
  // The monitors continue across the restart as if it had not happened: every series bit for bit.
  for (const char* series :
       {"energy/relative_change", "energy/interior_density_drift", "energy/pressure_work",
        "energy/shifting_work", "energy/viscous_work", "energy/collision_work",
        "devices/collisions", "devices/wall_corrections", "devices/reorderings"}) {
    const auto ma = monitor(a, series), mb = monitor(b, series);
    ASSERT_EQ(ma.size(), static_cast<std::size_t>(steps_a)) << series;
    ASSERT_EQ(mb.size(), ma.size()) << series;
    for (std::size_t i = 0; i < ma.size(); ++i) {
      if (!(std::isnan(ma[i]) && std::isnan(mb[i]))) {
        ASSERT_EQ(ma[i], mb[i]) << series << " " << i;
      }
    }
  }
  // One record per process: b's first ran k steps from step 0, its restart the rest from the
  // checkpoint's step (with a kept hierarchy an earlier one: those steps are run twice).
  const auto processes = read_process_records(b);
  ASSERT_EQ(processes.size(), 2u);
  EXPECT_EQ(processes[0].start_step, 0);
  EXPECT_EQ(processes[0].steps, k);
  EXPECT_EQ(processes[1].start_step, stopped.step);
  EXPECT_EQ(processes[1].steps, steps_a - stopped.step);
  EXPECT_EQ(processes[1].threads, 1);
  EXPECT_EQ(read_process_records(a).size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(SolveCommand, Restart,
                         ::testing::Values(RestartVariant::plain, RestartVariant::shifting,
                                           RestartVariant::reordering, RestartVariant::collisions,
                                           RestartVariant::multigrid, RestartVariant::momentum),
                         [](const auto& info) {
                           switch (info.param) {
                             case RestartVariant::plain:
                               return "WithoutShifting";
                             case RestartVariant::shifting:
                               return "WithShifting";
                             case RestartVariant::reordering:
                               return "WithReordering";
                             case RestartVariant::multigrid:
                               return "WithAKeptMultigridHierarchy";
                             case RestartVariant::momentum:
                               return "WithTheMomentumSurfacePressure";
                             default:
                               return "WithCollisions";
                           }
                         });

// Reordering puts the fluid in the same order whatever order case.h5 holds it in, so the run is
// the same to the bit; snapshots list the particles by id either way.
TEST(SolveCommand, ReorderingMakesTheRunIndependentOfTheOrderTheParticlesCameIn) {
  testing::TempDir dir;
  const auto a = dir.path() / "a", b = dir.path() / "b", c = dir.path() / "c";
  const std::vector<std::string> sets{"particles.dx=0.0073", "time.end=0.03",
                                      "time.output_interval=0.01", "particles.reorder_interval=1"};
  for (const auto& out : {a, b, c})
    ASSERT_EQ(preprocess(library_case("dam_break_flat"), out, sets).status, 0);
  reverse_fluid_order(b);
  {
    // Without reordering the reversed case is another computation (ILU(0) and the sums follow the
    // memory order), which shows the comparison below can fail.
    auto data = read_case_file(c / "case.h5");
    const std::string key = "reorder_interval = 1";
    const auto at = data.resolved_toml.find(key);
    ASSERT_NE(at, std::string::npos);
    data.resolved_toml.replace(at, key.size(), "reorder_interval = 0");
    write_case_file(c / "case.h5", data);
    reverse_fluid_order(c);
  }
  for (const auto& out : {a, b, c}) {
    const auto r = solve(out);
    ASSERT_EQ(r.status, 0) << r.output;
  }
  // The reversed fluid is put back in the first step at the latest.
  EXPECT_GE(device_count(b, "reorderings"), 1);
  const auto snaps_a = read_all_snapshots(a), snaps_b = read_all_snapshots(b),
             snaps_c = read_all_snapshots(c);
  ASSERT_EQ(snaps_a.size(), 4u);
  ASSERT_EQ(snaps_b.size(), snaps_a.size());
  ASSERT_EQ(snaps_c.size(), snaps_a.size());
  for (std::size_t i = 0; i < snaps_a.size(); ++i) {
    EXPECT_TRUE(std::is_sorted(snaps_b[i].id.begin(), snaps_b[i].id.end()));
    expect_identical(snaps_a[i], snaps_b[i], "snapshot " + std::to_string(i));
  }
  EXPECT_EQ(snaps_c.back().id, snaps_a.back().id);
  EXPECT_NE(snaps_c.back().u, snaps_a.back().u);
}

// ---- a detached drop falls ----------------------------------------------------------------------

TEST(SolveCommand, DetachedDropFallsUnderGravity) {
  // One particle lifted 0.2 m above still water (well outside every kernel support) must fall
  // freely: after 0.1 s it has dropped g t²/2 ≈ 0.049 m and moves down at g t ≈ 0.98 m/s.
  testing::TempDir dir;
  dir.write("case/bed.csv", "0.0, 0.0\n1.0, 0.0\n");
  const auto case_file =
      dir.write("case/case.toml",
                "[geometry]\nbottom = \"bed.csv\"\nx_min = 0.0\nx_max = 1.0\n"
                "height = 0.8\n[particles]\ndx = 0.02\n"
                "[time]\nend = 0.1\noutput_interval = 0.1\n"
                "[[fluid]]\ntype = \"level\"\nlevel = 0.2\nx0 = 0.0\nx1 = 1.0\n");
  const auto out = dir.path() / "out";
  ASSERT_EQ(preprocess(case_file, out).status, 0);
  auto data = read_case_file(out / "case.h5");
  const auto drop = fluid_particle_near(data, 0.5, 0.19);
  data.particles.zeta[drop] = 0.4;
  write_case_file(out / "case.h5", data);
  const auto r = solve(out);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto snaps = read_all_snapshots(out);
  ASSERT_EQ(snaps.size(), 2u);
  const auto& s = snaps.back();
  const auto it = std::find(s.id.begin(), s.id.end(), data.particles.id[drop]);
  ASSERT_NE(it, s.id.end());
  const auto i = static_cast<std::size_t>(it - s.id.begin());
  EXPECT_NEAR(s.v[i], -9.81 * 0.1, 0.05) << "the drop does not fall";
  EXPECT_NEAR(s.y[i], 0.4 - 0.5 * 9.81 * 0.01, 0.01) << "the drop does not fall";
}

// ---- 4. each blow-up cause is detected ---------------------------------------------------------

// A small preprocessed dam break whose case.h5 is then rigged by `rig`.
template <class Rig>
fs::path rigged_case(const testing::TempDir& dir, const std::vector<std::string>& sets, Rig rig) {
  const auto out = dir.path() / "out";
  const auto pre = preprocess(library_case("dam_break_flat"), out, sets);
  EXPECT_EQ(pre.status, 0) << pre.output;
  auto data = read_case_file(out / "case.h5");
  rig(data);
  write_case_file(out / "case.h5", data);
  return out;
}

void expect_failed_run(const fs::path& out, const Run& r, const std::string& cause) {
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find(cause), std::string::npos) << "expected \"" << cause << "\" in:\n"
                                                     << r.output;
  EXPECT_EQ(run_status(out).rfind("failed", 0), 0u) << run_status(out);
  EXPECT_NE(run_status(out).find(cause), std::string::npos) << run_status(out);
  // The per-step timers hold every step the process counted, the failing one included.
  const auto run = H5File::open_read(run_file_path(out));
  EXPECT_EQ(static_cast<std::int64_t>(run.read_doubles("/timing/step_wall_seconds").size()),
            run.attribute_int("/", "process_steps"));
  const auto snaps = read_all_snapshots(out);
  EXPECT_GE(snaps.size(), 1u);
  expect_no_temporary_files(out);
}

const std::vector<std::string> tiny_dam_break{"particles.dx=0.0073", "time.end=0.05",
                                              "time.output_interval=0.01"};

TEST(SolveCommand, NonFiniteVelocityIsNamedWithTheParticle) {
  testing::TempDir dir;
  std::int64_t id = -1;
  const auto out = rigged_case(dir, tiny_dam_break, [&](CaseData& data) {
    const auto i = fluid_particle_near(data, 0.07, 0.15);
    id = data.particles.id[i];
    data.particles.u[i] = std::numeric_limits<double>::quiet_NaN();
  });
  const auto r = solve(out);
  expect_failed_run(out, r, "non-finite");
  EXPECT_NE(r.output.find("particle id " + std::to_string(id) + " "), std::string::npos)
      << "expected particle id " << id << " in:\n"
      << r.output;
}

TEST(SolveCommand, ParticleLeavingTheDomainIsNamed) {
  testing::TempDir dir;
  std::int64_t id = -1;
  const auto out = rigged_case(dir, tiny_dam_break, [&](CaseData& data) {
    const auto i = fluid_particle_near(data, 0.07, 0.15);
    id = data.particles.id[i];
    data.particles.u[i] = -1e4;  // 1 m in the first step: through the left wall
  });
  const auto r = solve(out);
  expect_failed_run(out, r, "left the domain");
  EXPECT_NE(r.output.find("particle id " + std::to_string(id) + " "), std::string::npos)
      << "expected particle id " << id << " in:\n"
      << r.output;
  // solve.log keeps what the particle saw: itself first, then its neighbours.
  const auto text = solve_log(out);
  const auto at = text.find("neighbourhood of the failing particle");
  ASSERT_NE(at, std::string::npos) << text;
  EXPECT_NE(text.find("id " + std::to_string(id) + " kind 0", at), std::string::npos) << text;
  std::size_t rows = 0;
  for (auto k = text.find(" kind ", at); k != std::string::npos; k = text.find(" kind ", k + 1))
    ++rows;
  EXPECT_GT(rows, 5u) << "its neighbours are not listed:\n" << text;
}

TEST(SolveCommand, CollapsingTimeStepIsNamed) {
  // The collapsing column accelerates at ~g: the acceleration limit 0.25 √(dx/g) ≈ 7e-3 s falls
  // below a floor of 9e-3 s on the first step.
  testing::TempDir dir;
  auto sets = tiny_dam_break;
  sets.push_back("time.dt_min=0.009");
  sets.push_back("time.dt_max=0.01");
  sets.push_back("time.dt_initial=0.009");  // within [dt_min, dt_max], as the case reader requires
  const auto out = rigged_case(dir, sets, [](CaseData&) {});
  const auto r = solve(out);
  expect_failed_run(out, r, "time step collapsed");
  EXPECT_NE(r.output.find("time.dt_min"), std::string::npos) << r.output;
}

TEST(SolveCommand, DensityDriftBeyondTheGuardIsNamed) {
  // The column squeezed to 0.8 of its height packs its interior 24 % denser than the lattice.
  testing::TempDir dir;
  const auto out = rigged_case(dir, tiny_dam_break, [](CaseData& data) {
    for (std::size_t i = 0; i < data.particles.size(); ++i)
      if (data.particles.kind[i] == 0) data.particles.zeta[i] *= 0.8;
  });
  const auto r = solve(out);
  expect_failed_run(out, r, "interior fluid density drifted");
  EXPECT_NE(r.output.find("guard.density_drift"), std::string::npos) << r.output;
}

TEST(SolveCommand, EnergyBudgetAccountsForTheEnergyChange) {
  // The budget's terms (pressure work, shifting, viscosity, bed contact, collision, wall clamp)
  // must add up to E − E(0) up to the time-integration remainder: 0.15 s of the collapse at L/dx =
  // 20, where E changes by about 1 % of E(0).
  testing::TempDir dir;
  const auto out = rigged_case(
      dir, {"particles.dx=0.0073", "time.end=0.15", "time.output_interval=0.05"}, [](CaseData&) {});
  ASSERT_EQ(solve(out).status, 0);
  // run.h5 /monitors/energy: the relative change before each step, and each step's work by
  // sub-step. E after the first n steps is the sum of their n rows of work.
  const auto e = monitor(out, "energy/relative_change");
  ASSERT_GT(e.size(), 10u);
  const double e0 =
      H5File::open_read(run_file_path(out)).attribute_double("/monitors/energy", "initial_energy");
  double total = 0;
  for (const char* work : {"pressure_work", "shifting_work", "viscous_work", "bed_contact_work",
                           "collision_work", "wall_clamp_work"}) {
    const auto w = monitor(out, std::string("energy/") + work);
    ASSERT_EQ(w.size(), e.size()) << work;
    total += std::accumulate(w.begin(), w.end() - 1, 0.0);
  }
  const double gain = e.back();
  EXPECT_GT(e0, 60.0);
  EXPECT_GT(std::abs(gain * e0), 0.1);  // the collapse does change E
  EXPECT_NEAR(total, gain * e0, 0.05 * std::abs(gain * e0) + 0.01);
}

TEST(SolveCommand, EnergyRiseBeyondTheGuardIsNamed) {
  // A checkpoint whose fluid moves 1.5 m/s faster than the run left it holds ~80 % more energy
  // than the seeding had: the restarted run must stop at once, naming the guard and the budget.
  testing::TempDir dir;
  const auto out = rigged_case(dir, tiny_dam_break, [](CaseData&) {});
  ASSERT_EQ(solve(out, "--quiet --threads 1 --max-steps 2").status, 0);
  auto state = read_checkpoint(checkpoint_path(out));
  for (std::size_t i = 0; i < state.particles.size(); ++i)
    if (state.particles.kind[i] == 0) state.particles.u[i] += 1.5;
  write_checkpoint(out, state, read_checkpoint_log(checkpoint_path(out)));
  const auto r = solve(out, "--quiet --threads 1 --restart");
  expect_failed_run(out, r, "energy rose");
  EXPECT_NE(r.output.find("conservation limit at step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("guard.energy_gain"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the scheme is adding energy (pressure"), std::string::npos) << r.output;
}

TEST(SolveCommand, RunFileRecordsTheThreadsAndStepsOfItsOwnProcess) {
  // The restart's rate in summary.json divides its own steps by its own wall time; its thread
  // count must be its own too, not the first part's (here 2, then 1).
  testing::TempDir dir;
  auto sets = tiny_dam_break;
  sets.push_back("ppe.solver=\"bicgstab_ilu0\"");  // no kept hierarchy: the checkpoint is at step 3
  const auto out = rigged_case(dir, sets, [](CaseData&) {});
  ASSERT_EQ(solve(out, "--quiet --threads 2 --max-steps 3").status, 0);
  {
    const auto run = H5File::open_read(run_file_path(out));
    EXPECT_EQ(run.attribute_int("/", "process_threads"), 2);
    EXPECT_EQ(run.attribute_int("/", "process_steps"), 3);
  }
  ASSERT_EQ(read_checkpoint(checkpoint_path(out)).step, 3);
  ASSERT_EQ(solve(out, "--quiet --threads 1 --max-steps 5 --restart").status, 0);
  const auto run = H5File::open_read(run_file_path(out));
  EXPECT_EQ(run.attribute_int("/", "process_threads"), 1);
  EXPECT_EQ(run.attribute_int("/", "steps"), 8);  // --max-steps counts this process's steps
  EXPECT_EQ(run.attribute_int("/", "process_steps"), 5);
  // Each phase's time, step by step, for this process's steps; they add up to its total but for
  // the output after the last step (the final checkpoint).
  const auto totals = run.read_doubles("/timing/seconds");
  std::size_t k = 0;
  for (const auto& phase : PhaseTimers::phase_names) {
    const auto series = run.read_doubles("/timing/step_seconds/" + std::string(phase));
    ASSERT_EQ(series.size(), 5u) << phase;
    double sum = 0;
    for (const double s : series) {
      EXPECT_GE(s, 0.0) << phase;
      sum += s;
    }
    if (phase != "output")
      EXPECT_NEAR(sum, totals[k], 1e-12 * (1 + totals[k])) << phase;
    else
      EXPECT_LE(sum, totals[k]);
    ++k;
  }
  const auto operators = run.read_doubles("/timing/step_seconds/operators");
  EXPECT_GT(*std::min_element(operators.begin(), operators.end()), 0.0);
  // A step's wall time holds its phases (they do not overlap) and stays within the process's.
  const auto wall = run.read_doubles("/timing/step_wall_seconds");
  ASSERT_EQ(wall.size(), 5u);
  double wall_sum = 0;
  for (std::size_t s = 0; s < wall.size(); ++s) {
    double phases = 0;
    for (const auto& phase : PhaseTimers::phase_names)
      phases += run.read_doubles("/timing/step_seconds/" + std::string(phase))[s];
    EXPECT_GE(wall[s], phases * (1 - 1e-9)) << s;
    wall_sum += wall[s];
  }
  EXPECT_LE(wall_sum, run.attribute_double("/", "wall_seconds"));
}

TEST(SolveCommand, MultigridRunsKeepOpenMpiSessionStateToThemselves) {
  // Two runs side by side once shared Open MPI's session folder (jf.0 of every isolated
  // singleton) and one's MPI_Init failed when the other removed it: each run now has a folder of
  // its own under TMPDIR, and removes it at exit. The shared folder's place is taken by a file
  // here, so a run that still used it could not start at all; two at once, twice, must complete.
  testing::TempDir dir;
  const auto tmp = dir.path() / "tmp";
  fs::create_directories(tmp);
  std::array<char, 256> host{};
  ASSERT_EQ(gethostname(host.data(), host.size() - 1), 0);
  const auto shared = tmp / ("ompi." + std::string(host.data()) + "." + std::to_string(getuid()));
  std::ofstream(shared) << "not a folder";
  const auto a = rigged_case(dir, tiny_dam_break, [](CaseData&) {});
  const auto b = dir.path() / "b";
  fs::copy(a, b, fs::copy_options::recursive);
  for (int round = 0; round < 2; ++round) {
    const auto r = run_command("export TMPDIR=" + quoted(tmp) + "; " + std::string(BFSPH_SOLVE) +
                               " " + quoted(a) + " --quiet --threads 1 --max-steps 2 & " +
                               std::string(BFSPH_SOLVE) + " " + quoted(b) +
                               " --quiet --threads 1 --max-steps 2; s=$?; wait $! && exit $s");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  fs::remove(shared);
  EXPECT_TRUE(fs::is_empty(tmp)) << "a run left its session folder behind";
}

TEST(SolveCommand, ASplashFasterThanTheSpeedGuardIsNamed) {
  // Free fall from the top particle (0.288 m) is 2.38 m/s, so the default limit is 23.8 m/s; a
  // particle sent off at 40 m/s must stop the run by name even with the energy guard opened.
  testing::TempDir dir;
  auto sets = tiny_dam_break;
  sets.push_back("guard.energy_gain=1000");
  const auto out = rigged_case(dir, sets, [](CaseData&) {});
  ASSERT_EQ(solve(out, "--quiet --threads 1 --max-steps 2").status, 0);
  auto state = read_checkpoint(checkpoint_path(out));
  std::size_t splash = 0;
  while (state.particles.kind[splash] != 0) ++splash;
  state.particles.v[splash] = 40.0;
  write_checkpoint(out, state, read_checkpoint_log(checkpoint_path(out)));
  const auto r = solve(out, "--quiet --threads 1 --restart");
  expect_failed_run(out, r, "beyond guard.speed_factor");
  EXPECT_NE(r.output.find("speed limit at step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("free-fall speed (2.37"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("particle id " + std::to_string(state.particles.id[splash]) + " "),
            std::string::npos)
      << r.output;
}

// ---- 5. bad inputs -----------------------------------------------------------------------------

TEST(SolveCommand, FolderWithoutCaseFileIsAnInputError) {
  testing::TempDir dir;
  fs::create_directories(dir.path() / "empty");
  const auto r = solve(dir.path() / "empty");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("case.h5"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(run_file_path(dir.path() / "empty")));
}

TEST(SolveCommand, TruncatedCaseFileIsAnInputError) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_EQ(preprocess(library_case("dam_break_flat"), out, tiny_dam_break).status, 0);
  fs::resize_file(out / "case.h5", fs::file_size(out / "case.h5") / 2);
  const auto r = solve(out);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("case.h5"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(run_file_path(out)));
}

TEST(SolveCommand, RestartWithoutCheckpointIsAnInputError) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_EQ(preprocess(library_case("dam_break_flat"), out, tiny_dam_break).status, 0);
  const auto r = solve(out, "--quiet --threads 1 --restart");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("checkpoint.h5"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(snapshot_dir(out)));
}

// ---- 6. SIGTERM --------------------------------------------------------------------------------

TEST(SolveCommand, SigtermLeavesACheckpointToRestartFrom) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  const auto pre = preprocess(library_case("still_water_bump"), out,
                              {"time.end=2.0", "time.output_interval=0.1"});
  ASSERT_EQ(pre.status, 0) << pre.output;

  const std::string solve_bin = BFSPH_SOLVE, out_arg = out.string();
  const auto log = dir.path() / "solve.out";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    FILE* f = std::freopen(log.c_str(), "w", stderr);
    (void)f;
    execl(solve_bin.c_str(), solve_bin.c_str(), out_arg.c_str(), "--quiet", "--threads", "1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Signal once the run is well under way (its third snapshot exists), at the latest after 30 s.
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(snapshot_path(out, 2)) &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 143);
  EXPECT_EQ(run_status(out), "interrupted");
  ASSERT_TRUE(fs::is_regular_file(checkpoint_path(out)));
  const auto state = read_checkpoint(checkpoint_path(out));
  EXPECT_GT(state.time, 0.0);
  EXPECT_LT(state.time, 2.0) << "the run ended before the signal arrived";
  read_all_snapshots(out);
  expect_no_temporary_files(out);

  const auto r = solve(out, "--quiet --threads 1 --restart");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(run_status(out), "completed");
  const auto snaps = read_all_snapshots(out);
  ASSERT_EQ(snaps.size(), 21u);
  EXPECT_NEAR(snaps.back().time, 2.0, 1e-12);
}

}  // namespace
}  // namespace bfsph::solver
