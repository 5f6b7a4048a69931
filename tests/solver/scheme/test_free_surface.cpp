// Free-surface detection on a block of lattice particles over a bed: the top row is flagged, the
// interior is not, and the outward normal of the top row points up (normal to ζ = const).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "operators/neighbour_list.hpp"
#include "scheme/free_surface.hpp"
#include "scheme_layout.hpp"

namespace bfsph::solver {
namespace {

// Detection over a flat bed with the given thresholds (∇·r candidates below 1.75).
FreeSurface detect(const test::SchemeLayout& s, double certain, double gradient, double sector) {
  operators::NeighbourList nl(operators::Kernel::from_spacing(s.dx));
  nl.build(s.xi, s.zeta);
  const std::vector<double> dh(s.size(), 0.0);
  FreeSurface fs;
  detect_free_surface(nl, s.volume, s.kind, dh, 1.75, certain, gradient, sector, {}, 1.0, fs);
  return fs;
}

struct Block {
  test::SchemeLayout s;
  operators::NeighbourList nl;
  FreeSurface fs;
  Block(double slope, double threshold = 1.75, double certain = 1.45, double gradient = 0.3,
        double sector = 90)
      : s(test::make_scheme_layout(0.02, 20, 8, 8)), nl(operators::Kernel::from_spacing(0.02)) {
    nl.build(s.xi, s.zeta);
    const std::vector<double> dh(s.size(), slope);
    detect_free_surface(nl, s.volume, s.kind, dh, threshold, certain, gradient, sector, {}, 1.0,
                        fs);
  }
};

TEST(FreeSurface, TopRowIsFlaggedAndTheInteriorIsNot) {
  const Block b(0.0);
  const auto& s = b.s;
  ASSERT_EQ(b.fs.flag.size(), s.size());
  for (std::size_t a = 0; a < s.nx; ++a) {
    EXPECT_EQ(b.fs.flag[s.fluid(a, s.nz - 1)], 1) << "top row, column " << a;
    for (std::size_t row = 0; row + 3 < s.nz; ++row)
      EXPECT_EQ(b.fs.flag[s.fluid(a, row)], 0) << "column " << a << " row " << row;
  }
  // Interior particles read the full lattice value ∇·r = 2 (within the lattice's quadrature error).
  EXPECT_NEAR(b.fs.position_divergence[s.fluid(s.nx / 2, 2)], 2.0, 0.05);
  EXPECT_LT(b.fs.position_divergence[s.fluid(s.nx / 2, s.nz - 1)], 1.5);
  // Fixed particles are never surface particles.
  std::size_t flagged = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != 0) {
      EXPECT_EQ(b.fs.flag[i], 0) << i;
    }
    flagged += b.fs.flag[i] != 0;
  }
  EXPECT_EQ(b.fs.count, flagged);
}

TEST(FreeSurface, ThresholdMovesTheSurfaceLayer) {
  const Block none(0.0, 0.0, 0.0, 0.0), all(0.0, 10.0, 10.0);
  EXPECT_EQ(none.fs.count, 0u);
  EXPECT_EQ(all.fs.count, all.s.nx * all.s.nz);
}

TEST(FreeSurface, ScanRegionRejectsInteriorCandidates) {
  // Every fluid particle is a candidate, none is certain: the scan region must keep exactly the
  // top row, whose umbrella along the normal is empty.
  const Block b(0.0, 10.0, 0.0);
  const auto& s = b.s;
  EXPECT_EQ(b.fs.count, s.nx);
  for (std::size_t a = 0; a < s.nx; ++a) EXPECT_EQ(b.fs.flag[s.fluid(a, s.nz - 1)], 1) << a;
}

TEST(FreeSurface, TopRowNormalPointsUp) {
  const Block b(0.0);
  const auto& s = b.s;
  for (std::size_t a = 0; a < s.nx; ++a) {
    const auto i = s.fluid(a, s.nz - 1);
    EXPECT_NEAR(b.fs.normal_x[i], 0.0, 1e-12) << a;
    EXPECT_NEAR(b.fs.normal_y[i], 1.0, 1e-12) << a;
    EXPECT_NEAR(b.fs.normal_xi[i], 0.0, 1e-12) << a;
    EXPECT_NEAR(b.fs.normal_zeta[i], 1.0, 1e-12) << a;
  }
}

TEST(FreeSurface, OverASlopingBedTheNormalIsThatOfTheSurfaceParallelToTheBed) {
  // The same block over a bed of slope h′: the top row lies on ζ = const, i.e. y = h(x) + const,
  // whose physical outward normal is (−h′, 1)/√(1+h′²); computationally it still points up.
  const double slope = 0.4;
  const Block b(slope);
  const auto& s = b.s;
  const double c = 1 / std::sqrt(1 + slope * slope);
  for (std::size_t a = 0; a < s.nx; ++a) {
    const auto i = s.fluid(a, s.nz - 1);
    EXPECT_EQ(b.fs.flag[i], 1) << a;
    EXPECT_NEAR(b.fs.normal_x[i], -slope * c, 1e-12) << a;
    EXPECT_NEAR(b.fs.normal_y[i], c, 1e-12) << a;
    EXPECT_NEAR(b.fs.normal_xi[i], 0.0, 1e-12) << a;
    EXPECT_NEAR(b.fs.normal_zeta[i], 1.0, 1e-12) << a;
  }
}

// The CADAM bore's failure, rebuilt: a single fluid row crushed onto the bed (spacing 0.4 dx at
// ζ = 0.3 dx, walls below, nothing above). ∇·r counts the crowd (> 2: "interior"); the one-sided
// colour gradient makes every particle of the row a candidate, and the empty umbrella confirms it.
TEST(FreeSurface, ARowCrushedOntoTheBedIsSurface) {
  const double dx = 0.02;
  auto s = test::make_scheme_layout(dx, 20, 1, 4);
  std::vector<std::size_t> row;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == 0) {
      s.xi[i] = 0.3 * dx + 0.4 * dx * static_cast<double>(row.size());
      s.zeta[i] = 0.3 * dx;
      row.push_back(i);
    }
  const auto counted = detect(s, 1.45, 0.0, 0.0), one_sided = detect(s, 1.45, 0.3, 0.0);
  const auto mid = row[row.size() / 2];
  EXPECT_GT(counted.position_divergence[mid], 1.75);
  EXPECT_EQ(counted.flag[mid], 0);
  // (Within 3 dx of the left wall its particles above the row fill the umbrella: a corner.)
  for (const auto i : row)
    if (s.xi[i] > 3 * dx) {
      EXPECT_EQ(one_sided.flag[i], 1) << i;
    }
  EXPECT_NEAR(one_sided.normal_zeta[mid], 1.0, 1e-5);
}

// The back of a clump in a torn layer: a vertical face of fluid with air to its left and one
// stray particle up and to the left, inside the face particle's scan region. The umbrella is
// occupied; the 120° empty sector below the stray particle still marks the face.
TEST(FreeSurface, AnEmptySectorMarksTheSurfaceWhereTheUmbrellaIsOccupied) {
  const double dx = 0.02;
  auto s = test::make_scheme_layout(dx, 24, 8, 10);
  for (std::size_t a = 0; a < 8; ++a)  // columns left of the face are air
    for (std::size_t b = 0; b < s.nz; ++b) s.volume[s.fluid(a, b)] = 0;
  const auto face = s.fluid(8, 4);
  const double h = operators::Kernel::from_spacing(dx).h, angle = 150 * M_PI / 180;
  s.xi.push_back(s.xi[face] + 0.9 * h * std::cos(angle));
  s.zeta.push_back(s.zeta[face] + 0.9 * h * std::sin(angle));
  s.volume.push_back(dx * dx);
  s.kind.push_back(0);
  // Certain threshold 0: every candidate needs confirmation (the bore's particle had ∇·r > 1.45).
  const auto umbrella_only = detect(s, 0.0, 0.3, 0.0), with_sector = detect(s, 0.0, 0.3, 90.0);
  EXPECT_EQ(umbrella_only.candidate[face], 1);
  EXPECT_EQ(umbrella_only.flag[face], 0);
  EXPECT_EQ(with_sector.flag[face], 1);
  // One column in, the face's own particles fill every sector: still interior.
  EXPECT_EQ(with_sector.flag[s.fluid(10, 4)], 0);
}

TEST(FreeSurface, SurfaceDepthIsHalfTheCell) {
  Block b(0.0);
  auto volume = b.s.volume;
  const auto top = b.s.fluid(3, b.s.nz - 1);
  volume[top] = 0.8 * b.s.dx * b.s.dx;  // a column fitted to the surface: a shorter top cell
  surface_depth(volume, b.s.dx, b.fs);
  for (std::size_t i = 0; i < b.s.size(); ++i) {
    const double expected = b.fs.flag[i] ? 0.5 * volume[i] / b.s.dx : 0.0;
    EXPECT_DOUBLE_EQ(b.fs.depth[i], expected) << i;
  }
  EXPECT_DOUBLE_EQ(b.fs.depth[top], 0.4 * b.s.dx);
}

}  // namespace
}  // namespace bfsph::solver
