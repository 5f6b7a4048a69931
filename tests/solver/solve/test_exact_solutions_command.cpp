// Exact answers through the real commands. A block of water released on a uniform frictionless
// incline: whatever the block does inside (its ends collapse), the bed pushes only along its
// normal and the free surface not at all, so its centre of mass accelerates at exactly g sin θ
// along the slope. A standing wave in a closed tank: linear theory's period, no growth. And the
// planar surface of a parabolic basin, whose oscillation has Thacker's exact period.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "io/run_files.hpp"
#include "run_command.hpp"
#include "temp_dir.hpp"

namespace bfsph::solver {
namespace {

namespace fs = std::filesystem;
using testing::quoted;
using testing::run_command;

// bfsph-preprocess CASE_FILE [SETS] -o OUT, then bfsph-solve OUT on one thread; the solver's exit
// status (a failed preprocess is a test failure).
int preprocess_and_solve(const fs::path& case_file, const fs::path& out,
                         const std::string& sets = "") {
  const auto pre = run_command(std::string(BFSPH_PREPROCESS) + " " + quoted(case_file) + " " +
                               sets + " -o " + quoted(out));
  EXPECT_EQ(pre.status, 0) << pre.output;
  return run_command(std::string(BFSPH_SOLVE) + " " + quoted(out) + " --quiet --threads 1").status;
}

struct InclineRun {
  double acceleration = 0;  // least-squares slope of the mean along-slope velocity [m/s²]
  double end_time = 0;      // of the last snapshot
  std::string log;
};

// A 1 m × 0.2 m (vertical) block on the bed z = −s x, 2.5 m from either wall of an 8 m tank, for
// `end` seconds (its uphill end runs back about 2 √(g H) t, so it reaches no wall).
InclineRun release_block(const testing::TempDir& dir, double slope, double end,
                         const std::string& sets = "") {
  std::ostringstream bed, toml;
  bed << "x,z\n0,0\n8," << -8 * slope << "\n";
  dir.write("bed.csv", bed.str());
  const auto y = [slope](double x, double above) { return -slope * x + above; };
  toml << "[case]\nname = \"incline_block\"\n"
       << "[geometry]\nbottom = \"bed.csv\"\nx_min = 0.0\nx_max = 8.0\nheight = 0.6\n"
       << "[particles]\ndx = 0.02\n"
       << "[time]\nend = " << end << "\noutput_interval = 0.025\n"
       << "[[fluid]]\ntype = \"polygon\"\npoints = [[2.5, " << y(2.5, -1) << "], [3.5, "
       << y(3.5, -1) << "], [3.5, " << y(3.5, 0.2) << "], [2.5, " << y(2.5, 0.2) << "]]\n";
  const auto case_file = dir.write("case.toml", toml.str());
  const auto out = dir.path() / "out";
  preprocess_and_solve(case_file, out, sets);  // a run the guard stops is scored to its stop
  InclineRun r;
  r.log = testing::read_file_bytes(out / "solve.log");
  const double norm = std::hypot(1.0, slope);
  std::vector<double> t, along;
  for (const auto& p : list_snapshots(out)) {
    const auto s = read_snapshot(p);
    if (s.time == 0) continue;  // the seeding: u = 0 before the first step
    double sum = 0;
    for (std::size_t i = 0; i < s.size(); ++i) sum += (s.u[i] - slope * s.v[i]) / norm;
    t.push_back(s.time);
    along.push_back(sum / static_cast<double>(s.size()));  // equal volumes: a polygon's lattice
    r.end_time = s.time;
  }
  if (t.size() < 2) return r;
  double tm = 0, um = 0;
  for (std::size_t k = 0; k < t.size(); ++k) tm += t[k] / t.size(), um += along[k] / t.size();
  double num = 0, den = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    num += (t[k] - tm) * (along[k] - um);
    den += (t[k] - tm) * (t[k] - tm);
  }
  r.acceleration = num / den;
  return r;
}

class InclineBlock : public ::testing::TestWithParam<double> {};

// The pressure step, corrector included, is what moves the centre of mass: the measured values
// are in docs/decisions.md.
TEST_P(InclineBlock, CentreOfMassAcceleratesAtGSinTheta) {
  const double slope = GetParam();
  testing::TempDir dir;
  const auto run = release_block(dir, slope, 0.3);
  const double exact = 9.81 * slope / std::hypot(1.0, slope);
  std::cout << "slope " << slope << ": a = " << run.acceleration << " m/s², g sin θ = " << exact
            << " (" << 100 * (run.acceleration / exact - 1) << " %)\n";
  EXPECT_NEAR(run.end_time, 0.3, 1e-9) << run.log;
  EXPECT_NEAR(run.acceleration / exact, 1.0, 0.03)
      << "a = " << run.acceleration << " m/s², g sin θ = " << exact;
}

INSTANTIATE_TEST_SUITE_P(Slopes, InclineBlock, ::testing::Values(0.05, 0.2, 0.5, 1.0));

// The first sloshing mode of a 2 m tank of depth 0.3 m, released from a tilted surface (±0.01 m,
// linear): ω² = g k tanh(k H), k = π / L, a period of 2.415 s. Measured 2026-12-22 (printed with
// ctest -V): 2.49 s (+3.1 %), high waters 7.1, 7.7 and 6.7 mm.
TEST(StandingWave, SloshesAtLinearTheorysPeriodWithoutGrowing) {
  testing::TempDir dir;
  dir.write("bed.csv", "x,z\n0,0\n2,0\n");
  const auto case_file =
      dir.write("case.toml",
                "[case]\nname = \"standing_wave\"\n"
                "[geometry]\nbottom = \"bed.csv\"\nx_min = 0.0\nx_max = 2.0\nheight = 0.5\n"
                "[particles]\ndx = 0.02\n[time]\nend = 7.5\noutput_interval = 0.02\n"
                "[[fluid]]\ntype = \"polygon\"\npoints = [[0.0, -0.1], [2.0, -0.1], [2.0, 0.29], "
                "[0.0, 0.31]]\n");
  const auto out = dir.path() / "out";
  ASSERT_EQ(preprocess_and_solve(case_file, out), 0);
  // The surface at the left wall: the highest particle of the wall column.
  std::vector<double> t, top;
  for (const auto& p : list_snapshots(out)) {
    const auto s = read_snapshot(p);
    double y = -1;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.x[i] < 0.05) y = std::max(y, s.y[i]);
    t.push_back(s.time);
    top.push_back(y);
  }
  double mean = 0;
  for (double y : top) mean += y / static_cast<double>(top.size());
  std::vector<double> peak_t, peak;
  for (std::size_t k = 1; k + 1 < top.size(); ++k)
    if (top[k] - mean > 0.004 && top[k] > top[k - 1] && top[k] >= top[k + 1])
      peak_t.push_back(t[k]), peak.push_back(top[k] - mean);
  ASSERT_EQ(peak.size(), 3u) << "the left wall's high waters";
  const double period = (peak_t.back() - peak_t.front()) / 2;
  const double k = M_PI / 2.0, exact = 2 * M_PI / std::sqrt(9.81 * k * std::tanh(k * 0.3));
  std::cout << "period " << period << " s, linear theory " << exact << " s; high waters " << peak[0]
            << ", " << peak[1] << ", " << peak[2] << " m\n";
  EXPECT_NEAR(period / exact, 1.0, 0.04);
  EXPECT_LT(peak[2], 1.1 * peak[0]) << "the wave grows";
  EXPECT_GT(peak[2], 0.7 * peak[0]) << "the wave is damped";
}

// Thacker (1981): in the basin h(x) = h0 ((x − c)² / a² − 1) a planar free surface stays planar
// and oscillates with the period 2π a / √(2 g h0), 4.486 s for a = 1 m, h0 = 0.1 m (shallow
// water; h0 / a = 0.1 keeps the vertical accelerations small). Released at rest with the surface
// tilted by 0.02, the water's centre of mass swings back to its start after each period.
// Measured 2026-12-22: 4.425 s over two periods (−1.4 %); its shoreline is a layer of one or two
// particles, where the energy rises by 3.5 % over the 9 s.
TEST(ThackerBasin, PlanarSurfaceOscillatesWithThackersPeriod) {
  testing::TempDir dir;
  const double a = 1.0, h0 = 0.1, c = 1.5;
  std::ostringstream bed;
  bed << "x,z\n" << std::setprecision(10);
  for (int k = 0; k <= 600; ++k) {
    const double x = 3.0 * k / 600;
    bed << x << ',' << std::min(h0 * ((x - c) * (x - c) / (a * a) - 1), 0.12) << '\n';
  }
  dir.write("bed.csv", bed.str());
  const auto case_file = dir.write(
      "case.toml",
      "[case]\nname = \"thacker_basin\"\n"
      "[geometry]\nbottom = \"bed.csv\"\nx_min = 0.0\nx_max = 3.0\nheight = 0.3\n"
      "smoothing_length = 0.02\n[particles]\ndx = 0.01\n[time]\nend = 9.0\noutput_interval = 0.05\n"
      "[[fluid]]\ntype = \"polygon\"\npoints = [[0.0, -0.5], [3.0, -0.5], [3.0, 0.03], [0.0, "
      "-0.03]]\n");
  const auto out = dir.path() / "out";
  ASSERT_EQ(preprocess_and_solve(case_file, out), 0);
  std::vector<double> t, centre;
  for (const auto& p : list_snapshots(out)) {
    const auto s = read_snapshot(p);
    double sum = 0;
    for (double x : s.x) sum += x;
    t.push_back(s.time);
    centre.push_back(sum / static_cast<double>(s.size()) - c);
  }
  std::vector<double> returns;  // the times the centre is back at a maximum
  for (std::size_t k = 1; k + 1 < centre.size(); ++k)
    if (centre[k] > 0.05 && centre[k] > centre[k - 1] && centre[k] >= centre[k + 1])
      returns.push_back(t[k]);
  ASSERT_EQ(returns.size(), 2u) << "two periods in 9 s";
  const double period = returns.back() / 2;
  const double exact = 2 * M_PI * a / std::sqrt(2 * 9.81 * h0);
  std::cout << "period " << period << " s, Thacker " << exact << " s\n";
  EXPECT_NEAR(period / exact, 1.0, 0.03);
}

}  // namespace
}  // namespace bfsph::solver
