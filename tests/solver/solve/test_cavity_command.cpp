// The lid-driven cavity through the real commands at a very coarse resolution (L/dx = 16, 300
// steps, t = 3 s): the flow must turn the right way (clockwise for a lid moving to +x), the fluid
// under the lid must move with it, gravity must change nothing but the hydrostatic part of p
// (the piezometric q = p + ρ g y), and the postprocessor must score the centrelines.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bfsph/run_folder.hpp"
#include "temp_dir.hpp"

namespace bfsph::solver {
namespace {

namespace fs = std::filesystem;

int run_command(const std::string& command, std::string& output) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) output += buf.data();
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const fs::path case_file = fs::path(BFSPH_GEOMETRIES) / "lid_driven_cavity" / "case.toml";

// Preprocess (dx = 1/16, to t = 3 s) and solve; returns the last snapshot.
Snapshot run_cavity(const fs::path& out, const std::string& extra_sets = "") {
  std::string log;
  const std::string sets =
      " --set particles.dx=0.0625 --set time.end=3.0 --set "
      "time.output_interval=1.0" +
      extra_sets;
  EXPECT_EQ(run_command(std::string(BFSPH_PREPROCESS) + " '" + case_file.string() + "'" + sets +
                            " -o '" + out.string() + "'",
                        log),
            0)
      << log;
  EXPECT_EQ(
      run_command(std::string(BFSPH_SOLVE) + " '" + out.string() + "' --quiet --threads 1", log), 0)
      << log;
  const auto snaps = list_snapshots(out);
  if (snaps.empty()) {
    ADD_FAILURE() << "no snapshot: " << log;
    return {};
  }
  return read_snapshot(snaps.back());
}

// Mean of u (or v) over the particles within `r` of (x, y).
double mean_near(const Snapshot& s, double x, double y, double r, bool u) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (std::hypot(s.x[i] - x, s.y[i] - y) < r) {
      sum += u ? s.u[i] : s.v[i];
      ++n;
    }
  EXPECT_GT(n, 0) << "no particle near (" << x << ", " << y << ")";
  return n ? sum / n : std::nan("");
}

double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

TEST(CavityCommand, TurnsClockwiseAndDragsTheTopLayerWithTheLid) {
  bfsph::testing::TempDir tmp;
  const auto out = tmp.path() / "run";
  const auto s = run_cavity(out);
  ASSERT_GT(s.size(), 200u);
  EXPECT_NEAR(s.time, 3.0, 1e-9);
  // Angular momentum about the centre: negative = clockwise.
  double lz = 0, speed = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    lz += (s.x[i] - 0.5) * s.v[i] - (s.y[i] - 0.5) * s.u[i];
    speed = std::max(speed, std::hypot(s.u[i], s.v[i]));
  }
  EXPECT_LT(lz / static_cast<double>(s.size()), -0.01);
  EXPECT_LT(speed, 1.2);  // nothing faster than the lid (a little overshoot at the corners)
  const double dx = 0.0625;
  // The top row (y = 1 − dx/2) on the vertical centreline: Ghia's u/U there is ≈ 0.8.
  const double top = mean_near(s, 0.5, 1 - 0.5 * dx, 0.6 * dx, true);
  EXPECT_GT(top, 0.55);
  EXPECT_LT(top, 1.0);
  EXPECT_LT(mean_near(s, 0.5, 0.25, 1.5 * dx, true), -0.05);  // the return flow underneath
  EXPECT_LT(mean_near(s, 0.8, 0.5, 1.5 * dx, false), -0.05);  // down along the right wall
  EXPECT_GT(mean_near(s, 0.2, 0.5, 1.5 * dx, false), 0.02);   // up along the left wall
  // No particle left the box or sits outside it.
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_GT(s.y[i], 0.0);
    ASSERT_LT(s.y[i], 1.0);
    ASSERT_GT(s.x[i], 0.0);
    ASSERT_LT(s.x[i], 1.0);
  }

  // The postprocessor scores the centrelines against Ghia's Re = 100 columns and plots them.
  std::string log;
  ASSERT_EQ(run_command(std::string(BFSPH_POSTPROCESS) + " '" + out.string() + "'", log), 0) << log;
  const auto text = testing::read_file_bytes(out / "summary.json");
  ASSERT_NE(text.find("\"cavity\": {"), std::string::npos) << text;
  EXPECT_NEAR(json_number(text, "re"), 100.0, 1e-9);
  EXPECT_NEAR(json_number(text, "resolution"), 16.0, 1e-9);
  EXPECT_EQ(json_number(text, "u_points"), 15.0);
  EXPECT_EQ(json_number(text, "v_points"), 15.0);
  // Coarse and not yet steady, but the profiles must already have Ghia's shape.
  EXPECT_LT(json_number(text, "u_rmse"), 0.15);
  EXPECT_LT(json_number(text, "v_rmse"), 0.15);
  EXPECT_TRUE(fs::exists(out / "cavity_energy.csv"));
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(out / "plots" / "cavity_centrelines.png"));
  }
}

TEST(CavityCommand, GravityOnlyAddsHydrostaticPressure) {
  // With q = p + ρ g y gravity never enters the velocity: the flow with g = 9.81 must be the
  // flow with g = 0 (to the PPE tolerance), and p must differ by ρ g (ȳ − y) (mean p is 0).
  bfsph::testing::TempDir tmp;
  const auto a = run_cavity(tmp.path() / "g0", " --set time.end=0.5");
  const auto b = run_cavity(tmp.path() / "g", " --set time.end=0.5 --set physics.g=9.81");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 0u);
  double du = 0, ybar = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    du = std::max(du, std::hypot(a.u[i] - b.u[i], a.v[i] - b.v[i]));
    ybar += b.y[i];
  }
  ybar /= static_cast<double>(a.size());
  EXPECT_LT(du, 1e-4);
  // A snapshot's p was solved where the particles were before the step's move (y − Δt v), so
  // the hydrostatic part matches the stored y to ρ g times one step's displacement, at most
  // CFL · dx = 0.2 · 0.0625; on average (the moves cancel over the box) far better.
  double dp = 0, mean = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = (b.p[i] - a.p[i]) - 1.0 * 9.81 * (ybar - b.y[i]);
    dp = std::max(dp, std::abs(d));
    mean += d / static_cast<double>(a.size());
  }
  EXPECT_LT(dp, 9.81 * 0.2 * 0.0625);
  EXPECT_LT(std::abs(mean), 1e-3 * 9.81);
}

}  // namespace
}  // namespace bfsph::solver
