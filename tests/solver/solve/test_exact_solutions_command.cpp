// Exact answers through the real commands. A block of water released on a uniform frictionless
// incline: whatever the block does inside (its ends collapse), the bed pushes only along its
// normal and the free surface not at all, so its centre of mass accelerates at exactly g sin θ
// along the slope. A standing wave in a closed tank: linear theory's period, no growth, over a
// flat bed and over a slope, where the theory's period is computed here by finite elements. And
// the planar surface of a parabolic basin, whose oscillation has Thacker's exact period.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bfsph/run_folder.hpp"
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

// The surface at the left wall at every snapshot: the highest particle of the wall column.
void wall_column_top(const fs::path& out, std::vector<double>& t, std::vector<double>& top) {
  for (const auto& p : list_snapshots(out)) {
    const auto s = read_snapshot(p);
    double y = -1;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.x[i] < 0.05) y = std::max(y, s.y[i]);
    t.push_back(s.time);
    top.push_back(y);
  }
}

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
  wall_column_top(out, t, top);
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

// The first sloshing mode of linear potential flow in 0 < x < length, bed(x) < y < level:
// ∇²φ = 0, ∂φ/∂n = 0 on the bed and the walls, g ∂φ/∂y = ω² φ on the surface. Linear finite
// elements on a grid that follows the bed (each column cut into nz equal cells, each cell into two
// triangles): the weak form ∫∇φ·∇ψ = λ ∫ φ ψ over the surface needs no term for the Neumann
// conditions, and eliminating the nodes below the surface (a Schur complement) leaves the
// symmetric Dirichlet-to-Neumann map of the surface, whose eigenvalues against the surface's mass
// matrix are λ = ω² / g: the lowest, 0, is the constant, the next the first mode. The error falls
// as the square of the cells' size.
struct SloshingMode {
  double period = 0;
  std::vector<double> elevation;  // at x = length i / nx; largest |value| 1, positive at x = 0
};

SloshingMode first_sloshing_mode(double length, double level,
                                 const std::function<double(double)>& bed, int nx, int nz,
                                 double g = 9.81) {
  const int columns = nx + 1, below = columns * nz;  // surface nodes numbered last
  const auto node = [columns](int i, int j) { return j * columns + i; };
  std::vector<double> x(static_cast<std::size_t>(columns * (nz + 1))), y(x.size());
  for (int i = 0; i < columns; ++i) {
    const double xi = length * i / nx, b = bed(xi);
    for (int j = 0; j <= nz; ++j) {
      x[node(i, j)] = xi;
      y[node(i, j)] = b + (level - b) * j / nz;
    }
  }
  std::vector<Eigen::Triplet<double>> inner, coupling;
  Eigen::MatrixXd surface = Eigen::MatrixXd::Zero(columns, columns);
  const auto add = [&](int a, int b, double k) {
    if (a < below && b < below)
      inner.emplace_back(a, b, k);
    else if (a < below)
      coupling.emplace_back(a, b - below, k);
    else if (b >= below)
      surface(a - below, b - below) += k;
  };
  const auto triangle = [&](const std::array<int, 3>& v) {
    const double twice_area =
        (x[v[1]] - x[v[0]]) * (y[v[2]] - y[v[0]]) - (x[v[2]] - x[v[0]]) * (y[v[1]] - y[v[0]]);
    std::array<double, 3> gx, gy;  // 2 A ∇ of each vertex's hat function
    for (int a = 0; a < 3; ++a) {
      const int p = v[(a + 1) % 3], q = v[(a + 2) % 3];
      gx[a] = y[p] - y[q];
      gy[a] = x[q] - x[p];
    }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        add(v[a], v[b], (gx[a] * gx[b] + gy[a] * gy[b]) / (2 * std::abs(twice_area)));
  };
  // Alternating diagonals, so that the grid leans neither way.
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nz; ++j) {
      const int a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
      if ((i + j) % 2 == 0) {
        triangle({a, b, c});
        triangle({a, c, d});
      } else {
        triangle({a, b, d});
        triangle({b, c, d});
      }
    }
  Eigen::SparseMatrix<double> k_inner(below, below), k_coupling(below, columns);
  k_inner.setFromTriplets(inner.begin(), inner.end());
  k_coupling.setFromTriplets(coupling.begin(), coupling.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(k_inner);
  const Eigen::MatrixXd coupling_dense(k_coupling);
  const Eigen::MatrixXd dtn = surface - coupling_dense.transpose() * solver.solve(coupling_dense);
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(columns, columns);
  const double hx = length / nx;
  for (int i = 0; i < nx; ++i) {
    mass(i, i) += hx / 3;
    mass(i + 1, i + 1) += hx / 3;
    mass(i, i + 1) += hx / 6;
    mass(i + 1, i) += hx / 6;
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eigen(dtn, mass);
  SloshingMode mode;
  mode.period = 2 * M_PI / std::sqrt(g * eigen.eigenvalues()(1));
  Eigen::VectorXd shape = eigen.eigenvectors().col(1);
  shape /= shape.cwiseAbs().maxCoeff() * (shape(0) < 0 ? -1 : 1);
  mode.elevation.assign(shape.data(), shape.data() + shape.size());
  return mode;
}

// Shallow water over the depth d(x) falling linearly from d0 at x = 0 to dl at x = length:
// (g d η')' + ω² η = 0 is Bessel's equation of order 0 in z = 2 ω √(d / g) / s, s the slope, and
// η' = 0 at both walls makes J1(z0) Y1(zl) = J1(zl) Y1(z0). Its first root, found by bisection.
double shallow_water_period_on_slope(double length, double d0, double dl, double g = 9.81) {
  const double s = (d0 - dl) / length;
  const auto walls = [&](double omega) {  // 0 where η' = 0 at both walls
    const double z0 = 2 * omega * std::sqrt(d0 / g) / s, zl = 2 * omega * std::sqrt(dl / g) / s;
    return std::cyl_bessel_j(1.0, z0) * std::cyl_neumann(1.0, zl) -
           std::cyl_bessel_j(1.0, zl) * std::cyl_neumann(1.0, z0);
  };
  double lo = 0, hi = 1e-3;  // steps of 1e-3 rad/s, far finer than the roots' spacing
  do {
    lo = hi;
    hi += 1e-3;
  } while (walls(lo) * walls(hi) > 0);
  for (int k = 0; k < 100; ++k) {
    const double mid = (lo + hi) / 2;
    (walls(mid) * walls(lo) > 0 ? lo : hi) = mid;
  }
  return 2 * M_PI / lo;
}

// The reference of the test below, checked where the answer is known: tanh theory on a flat bed,
// shallow water's Bessel solution over a shallow slope, and the convergence on the slope itself.
TEST(SloshingReference, MatchesTanhTheoryBesselsShallowSlopeAndConverges) {
  const auto flat = [](double) { return 0.0; };
  const double k = M_PI / 2.0, tanh_theory = 2 * M_PI / std::sqrt(9.81 * k * std::tanh(k * 0.3));
  const double flat_fe = first_sloshing_mode(2.0, 0.3, flat, 100, 40).period;
  std::cout << "flat bed: " << flat_fe << " s, tanh theory " << tanh_theory << " s\n";
  EXPECT_NEAR(flat_fe / tanh_theory, 1.0, 2e-4);

  // kh ≈ 0.05, where potential flow is shallow water to (kh)² / 6 ≈ 4e-4.
  const auto shallow_slope = [](double x) { return 0.01 * x; };
  const double shallow_fe = first_sloshing_mode(2.0, 0.04, shallow_slope, 100, 10).period;
  const double bessel = shallow_water_period_on_slope(2.0, 0.04, 0.02);
  std::cout << "depth 0.04 to 0.02 m: " << shallow_fe << " s, shallow water " << bessel << " s\n";
  EXPECT_NEAR(shallow_fe / bessel, 1.0, 1e-3);

  const auto slope = [](double x) { return 0.1 * x; };
  std::vector<double> periods;
  for (int n : {1, 2, 4})
    periods.push_back(first_sloshing_mode(2.0, 0.4, slope, 50 * n, 20 * n).period);
  std::cout << std::setprecision(7) << "1:10 slope, level 0.4 m: " << periods[0] << ", "
            << periods[1] << ", " << periods[2] << " s\n";
  const double order = std::log2((periods[1] - periods[0]) / (periods[2] - periods[1]));
  EXPECT_NEAR(order, 2.0, 0.2) << "second-order convergence";
  EXPECT_LT(std::abs(periods[1] / periods[2] - 1), 2e-4) << "the grid the test below uses";
}

struct HighWaters {
  std::vector<double> time, height;  // height above the record's mean
};

// Water at rest in a 2 m tank over the bed z = slope x, its surface level + amplitude · the mode's
// elevation, for `end` seconds; the high waters at the left wall,
// each placed by the parabola through its snapshot and the two beside it (the 0.02 s between
// snapshots would otherwise round the period to 0.4 %).
HighWaters slosh(const testing::TempDir& dir, const std::string& name, double slope, double level,
                 double amplitude, const SloshingMode& mode, double end) {
  std::ostringstream bed, toml;
  bed << "x,z\n0,0\n2," << 2 * slope << "\n";
  dir.write(name + ".csv", bed.str());
  toml << std::setprecision(10) << "[case]\nname = \"" << name << "\"\n"
       << "[geometry]\nbottom = \"" << name << ".csv\"\nx_min = 0.0\nx_max = 2.0\nheight = 0.5\n"
       << "[particles]\ndx = 0.02\n[time]\nend = " << end << "\noutput_interval = 0.02\n"
       << "[[fluid]]\ntype = \"polygon\"\npoints = [[0.0, -0.1], [2.0, -0.1]";
  const auto n = mode.elevation.size();
  for (std::size_t i = n; i-- > 0;)
    toml << ", [" << 2.0 * static_cast<double>(i) / static_cast<double>(n - 1) << ", "
         << level + amplitude * mode.elevation[i] << "]";
  toml << "]\n";
  const auto out = dir.path() / name;
  EXPECT_EQ(preprocess_and_solve(dir.write(name + ".toml", toml.str()), out), 0);
  std::vector<double> t, top;  // the highest particle of the wall column
  wall_column_top(out, t, top);
  HighWaters high;
  if (top.empty()) return high;
  double mean = 0;
  for (double y : top) mean += y / static_cast<double>(top.size());
  for (std::size_t k = 1; k + 1 < top.size(); ++k) {
    const double a = top[k - 1] - mean, b = top[k] - mean, c = top[k + 1] - mean;
    if (b < (top[0] - mean) / 2 || b <= a || b < c) continue;
    const double offset = (a - c) / (2 * (a - 2 * b + c));  // in snapshots, within ±1/2
    high.time.push_back(t[k] + offset * (t[k + 1] - t[k]));
    high.height.push_back(b - (a - c) * offset / 4);
  }
  return high;
}

// The first sloshing mode of the same 2 m tank over a 1:10 slope, bed z = 0.1 x, still level
// 0.4 m: 0.4 m deep at the left wall, 0.2 m (10 particles) at the right, 0.3 m on average, so the
// bottom-fitted map's metric terms act at h' = 0.1 throughout. Linear potential theory (the
// finite elements above) gives 2.439 s. The period must be within 3 % of it, which shallow
// water's Bessel solution (2.355 s, kh = 0.47) would fail; tanh theory at the mean depth
// (2.415 s) would not, since the slope lengthens the period by only 1.0 %, less than the scheme's
// own error at 15 particles per depth (+1.9 % on the flat bed released from its mode, +3.1 % from
// a tilt, above). The ratio to a flat tank of the same volume, run alike, cancels that error: it
// must show the slope's 1.0 % to within 0.5 %, which tanh theory (a ratio of 1) fails. Released
// from the mode's own shape, 6 mm (3 % of the depth) at the right wall where it is largest, so
// that no other mode starts. Measured 2026-12-22 (ctest -V): 2.4855 s (+1.9 %), the flat control
// 2.4608 s against 2.4151 s, ratio 1.0100 against 1.0100; high waters at the left wall 4.8, 4.6
// and 4.3 mm.
TEST(StandingWave, OverASlopeSloshesAtPotentialTheorysPeriodWithoutGrowing) {
  const auto slope_bed = [](double x) { return 0.1 * x; };
  const auto flat_bed = [](double) { return 0.0; };
  const auto over_slope = first_sloshing_mode(2.0, 0.4, slope_bed, 100, 40);
  const auto over_flat = first_sloshing_mode(2.0, 0.3, flat_bed, 100, 40);
  testing::TempDir dir;
  const auto slope = slosh(dir, "slope", 0.1, 0.4, 0.006, over_slope, 8.0);
  const auto flat = slosh(dir, "flat", 0.0, 0.3, 0.006, over_flat, 8.0);
  ASSERT_EQ(slope.time.size(), 3u) << "the left wall's high waters over the slope";
  ASSERT_EQ(flat.time.size(), 3u) << "the left wall's high waters over the flat bed";
  const double period = (slope.time[2] - slope.time[0]) / 2;
  const double control = (flat.time[2] - flat.time[0]) / 2;
  const double ratio = period / control, theory_ratio = over_slope.period / over_flat.period;
  std::cout << std::setprecision(5) << "over the slope: period " << period << " s, theory "
            << over_slope.period << " s (" << 100 * (period / over_slope.period - 1)
            << " %); high waters " << slope.height[0] << ", " << slope.height[1] << ", "
            << slope.height[2] << " m\nflat control: period " << control << " s, theory "
            << over_flat.period << " s; the slope lengthens the period by " << 100 * (ratio - 1)
            << " %, theory " << 100 * (theory_ratio - 1) << " %\n";
  EXPECT_NEAR(period / over_slope.period, 1.0, 0.03);
  EXPECT_NEAR(ratio / theory_ratio, 1.0, 0.005) << "the slope's lengthening of the period";
  EXPECT_LT(slope.height[2], 1.1 * slope.height[0]) << "the wave grows";
  EXPECT_GT(slope.height[2], 0.7 * slope.height[0]) << "the wave is damped";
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
