// The gauge-depth definitions on synthetic particle sets, where the right answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gauges.hpp"
#include "surface_profile.hpp"

namespace bfsph::post {
namespace {

// A power of two: lattice positions and x_g ± dx are exact in binary, so a gauge on a column's
// centre or edge meets the strip's ends as in exact arithmetic, with no round-off to decide.
constexpr double dx = 1.0 / 64;

// A bed line h(x) = slope · (x − 0.5); slope 0 is a flat bed at 0.
struct Bed {
  double slope = 0;
  double at(double x) const { return slope * (x - 0.5); }
};

// Fluid particles in the physical plane, as a snapshot gives them (x = ξ, y = ζ + h(ξ)).
struct Cloud {
  Bed bed;
  std::vector<double> x, y, volume;
  void add(double xi, double zeta, double v = dx * dx) {
    x.push_back(xi);
    y.push_back(zeta + bed.at(xi));
    volume.push_back(v);
  }
  // Lattice columns over [x0, x1), each `layers` particles deep (depth layers · dx over its bed).
  void add_column(double x0, double x1, int layers) {
    for (int k = 0; x0 + (k + 0.5) * dx < x1; ++k)
      for (int j = 0; j < layers; ++j) add(x0 + (k + 0.5) * dx, (j + 0.5) * dx);
  }
  double vol(double x_gauge) const { return gauge_depth_vol(x, volume, x_gauge, dx); }
  double top(double x_gauge) const { return gauge_depth_top(x, y, x_gauge, dx, bed.at(x_gauge)); }
};

// Gauges on the edge between two lattice columns (columns from 0.25), on a column's centre and in
// between: the half-open strip must hold two columns wherever the gauge is.
const double gauge_positions[] = {0.5, 0.5 + 0.5 * dx, 0.517, 0.6033};

TEST(GaugeDepth, UniformColumnOverAFlatBed) {
  Cloud c;
  c.add_column(0.25, 0.75, 12);
  const double H = 12 * dx;
  for (const double xg : gauge_positions) {
    EXPECT_NEAR(c.vol(xg), H, 1e-14) << xg;
    // Over a flat bed the top particle's cell ends on the surface: exact too.
    EXPECT_NEAR(c.top(xg), H, 1e-14) << xg;
  }
}

TEST(GaugeDepth, UniformColumnOverASlopingBed) {
  // Water of uniform depth H over h = 0.4 (x − 0.5). vol counts the strip's water whatever bed it
  // stands on; top reads the highest particle in |x − x_g| < dx, which stands on a bed up to
  // 0.4 dx higher than the gauge's: within the lattice's half spacing.
  Cloud c;
  c.bed.slope = 0.4;
  c.add_column(0.25, 0.75, 12);
  const double H = 12 * dx;
  for (const double xg : gauge_positions) {
    EXPECT_NEAR(c.vol(xg), H, 1e-14) << xg;
    EXPECT_NEAR(c.top(xg), H, 0.5 * dx) << xg;
    EXPECT_GE(c.top(xg), H - 1e-14) << xg;  // the upslope neighbour's surface, never below
  }
}

TEST(GaugeDepth, FittedColumnsReadTheirDepthByVolume) {
  // The preprocessor fits a column of depth L with N = round(L/dx) particles of volume dx·L/N:
  // the strip's volume is then L per unit width, though L is no multiple of dx.
  Cloud c;
  const double L = 0.2137;
  const auto n = std::lround(L / dx);
  const double spacing = L / static_cast<double>(n);
  for (int k = 0; 0.25 + (k + 0.5) * dx < 0.75; ++k)
    for (long j = 0; j < n; ++j)
      c.add(0.25 + (k + 0.5) * dx, (static_cast<double>(j) + 0.5) * spacing, dx * spacing);
  for (const double xg : gauge_positions) {
    EXPECT_NEAR(c.vol(xg), L, 1e-14) << xg;
    EXPECT_NEAR(c.top(xg), L, 0.5 * dx) << xg;
  }
}

TEST(GaugeDepth, ASplashMovesTopButNotVol) {
  Cloud c;
  c.add_column(0.25, 0.75, 12);
  const double xg = 0.5 + 0.5 * dx, H = 12 * dx, vol = c.vol(xg);
  // The top particle of the column under the gauge thrown 10 dx above the surface: the water in
  // the strip is the same, its highest particle is not.
  std::size_t thrown = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    if (c.x[i] == xg && c.y[i] > c.y[thrown]) thrown = i;
  ASSERT_NEAR(c.y[thrown], H - 0.5 * dx, 1e-14);
  c.y[thrown] += 10 * dx;
  EXPECT_EQ(c.vol(xg), vol);
  EXPECT_NEAR(c.top(xg), H + 10 * dx, 1e-14);
  // A drop arriving from elsewhere adds its own volume, not its height.
  c.add(xg + 0.3 * dx, H + 20 * dx);
  EXPECT_NEAR(c.vol(xg), H + dx * dx / (2 * dx), 1e-14);
  EXPECT_NEAR(c.top(xg), H + 20.5 * dx, 1e-14);
}

TEST(GaugeDepth, NoParticlesIsDry) {
  Cloud c;
  EXPECT_EQ(c.vol(0.5), 0.0);
  EXPECT_EQ(c.top(0.5), 0.0);
  // Water beyond both windows, from x_g + dx (outside the half-open strip and the open window).
  for (const double x : {0.5 + dx, 0.5 + 1.5 * dx, 0.5 - 1.5 * dx}) c.add(x, 0.5 * dx);
  EXPECT_EQ(c.vol(0.5), 0.0);
  EXPECT_EQ(c.top(0.5), 0.0);
}

TEST(GaugeDepth, TheStripIsHalfOpen) {
  // A particle at x_g − dx is in vol's strip but not in top's open window.
  Cloud c;
  c.add(0.5 - dx, 0.5 * dx);
  EXPECT_EQ(c.vol(0.5), dx * dx / (2 * dx));
  EXPECT_EQ(c.top(0.5), 0.0);
}

TEST(FrontPosition, LargestXNearTheBedPlusHalfACell) {
  // The particle at x = 0.15 is 2.5 dx above the bed: it is not the front.
  const std::vector<double> x = {0.1, 0.11, 0.13, 0.15},
                            zeta = {0.5 * dx, 1.5 * dx, 0.5 * dx, 2.5 * dx};
  EXPECT_NEAR(front_position(x, zeta, dx), 0.13 + 0.5 * dx, 1e-12);
  EXPECT_TRUE(std::isnan(front_position(std::vector<double>{0.5}, std::vector<double>{1.0}, dx)));
}

TEST(FrontPosition, StrayParticleAheadOfTheFrontDoesNotCount) {
  std::vector<double> x, zeta;
  for (int i = 0; i < 20; ++i) {
    x.push_back((i + 0.5) * dx);
    zeta.push_back(0.5 * dx);
  }
  x.push_back(19.5 * dx + 2.5 * dx);  // 2.5 dx ahead of the last one
  zeta.push_back(0.5 * dx);
  EXPECT_NEAR(front_position(x, zeta, dx), 20 * dx, 1e-12);
}

// The profile is the vol gauge at every column boundary, found in one pass: on a ragged cloud
// (columns of 3 to 9 particles, fitted volumes, a splash) every station must read what a gauge
// there reads.
TEST(SurfaceProfile, IsTheVolGaugeAtEveryStation) {
  Cloud c;
  for (int k = 0; k < 60; ++k) {
    const int layers = 3 + (k * 7) % 7;
    for (int j = 0; j < layers; ++j)
      c.add((k + 0.5) * dx, (j + 0.5) * dx, j + 1 == layers ? dx * dx * (1 + 0.01 * k) : dx * dx);
  }
  c.add(30.3 * dx, 40 * dx);  // a splash
  const auto p = surface_profile(c.x, c.volume, 0.0, 64 * dx, dx);
  ASSERT_EQ(p.x.size(), 63u);
  for (std::size_t k = 0; k < p.x.size(); ++k) {
    EXPECT_DOUBLE_EQ(p.x[k], static_cast<double>(k + 1) * dx);
    EXPECT_NEAR(p.depth[k], c.vol(p.x[k]), 1e-15) << k;
  }
  EXPECT_EQ(p.depth.back(), 0.0);  // columns 60 to 63 are dry
}

}  // namespace
}  // namespace bfsph::post
