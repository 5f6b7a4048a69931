// Fixed particles: which wall each belongs to, the Adami-type pressure extrapolation weights, the
// mirrored wall velocity and the colour volume of side-wall particles above the water.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "operators/neighbour_list.hpp"
#include "scheme/wall_boundary.hpp"
#include "scheme_layout.hpp"

namespace bfsph::solver {
namespace {

using operators::Kernel;

TEST(WallBoundary, ClassifyWallsOnHandPlacedParticles) {
  const std::vector<double> xi{0.5, 0.5, -0.1, 1.1, -0.1, 1.1, 0.0, 1.0, -0.01};
  const std::vector<double> zeta{0.2, -0.1, 0.3, 0.3, -0.1, -0.2, -0.05, -0.05, 0.0};
  const std::vector<std::int32_t> kind{0, 1, 1, 2, 2, 1, 1, 2, 1};
  const auto side = classify_walls(xi, zeta, kind, 0.0, 1.0);
  const std::vector<WallSide> expected{WallSide::none,  WallSide::bed,    WallSide::left,
                                       WallSide::right, WallSide::corner, WallSide::corner,
                                       WallSide::bed,   WallSide::bed,    WallSide::left};
  EXPECT_EQ(side, expected);
}

TEST(WallBoundary, ClassifyWallsOnASeededLayout) {
  const int layers = 3;
  const std::size_t nx = 10, nz = 6, rows = 12;
  const auto s = test::make_scheme_layout(0.05, nx, nz, rows, layers);
  const auto side = classify_walls(s.xi, s.zeta, s.kind, s.x_min, s.x_max);
  std::map<WallSide, std::size_t> count;
  for (std::size_t i = 0; i < s.size(); ++i) {
    ++count[side[i]];
    if (s.kind[i] == 0) {
      EXPECT_EQ(side[i], WallSide::none) << i;
    }
    if (side[i] == WallSide::bed) {
      EXPECT_LT(s.zeta[i], 0.0);
      EXPECT_GT(s.xi[i], s.x_min);
      EXPECT_LT(s.xi[i], s.x_max);
    }
    if (side[i] == WallSide::left) {
      EXPECT_LT(s.xi[i], s.x_min);
    }
    if (side[i] == WallSide::right) {
      EXPECT_GT(s.xi[i], s.x_max);
    }
    if (side[i] == WallSide::corner) {
      EXPECT_LT(s.zeta[i], 0.0);
    }
  }
  EXPECT_EQ(count[WallSide::none], nx * nz);
  EXPECT_EQ(count[WallSide::bed], nx * layers);
  EXPECT_EQ(count[WallSide::left], rows * layers);
  EXPECT_EQ(count[WallSide::right], rows * layers);
  EXPECT_EQ(count[WallSide::corner], 2u * layers * layers);
}

// A 10 × 6 block of fluid in a 12-row tank with its neighbour list and extrapolation weights.
struct Tank {
  test::SchemeLayout s = test::make_scheme_layout(0.05, 10, 6, 12);
  operators::NeighbourList nl{Kernel::from_spacing(0.05)};
  WallExtrapolation rows;
  Tank() {
    nl.build(s.xi, s.zeta);
    wall_extrapolation(nl, s.kind, rows);
  }
};

TEST(WallBoundary, PressureWeightsSumToOnePerWallParticleWithFluidNeighbours) {
  const Tank t;
  const auto& s = t.s;
  const auto& nl = t.nl;
  const auto& rows = t.rows;
  ASSERT_EQ(rows.has_fluid.size(), s.size());
  // Only the rows of fixed particles that see fluid are stored.
  std::size_t wall_pairs = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (rows.has_fluid[i]) wall_pairs += nl.end(i) - nl.begin(i);
  EXPECT_EQ(rows.weight.size(), wall_pairs);
  EXPECT_LT(rows.weight.size(), nl.pair_count() / 2);
  const auto nb = nl.neighbours();
  std::size_t with_fluid = 0, without = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    double sum = 0;
    bool any_fluid = false;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
      const auto j = static_cast<std::size_t>(nb[k]);
      EXPECT_GE(rows.weight_ij(i, k), 0.0);
      if (s.kind[i] == 0 || s.kind[j] != 0) {
        EXPECT_EQ(rows.weight_ij(i, k), 0.0) << i << "→" << j;
      }
      if (s.kind[i] != 0 && s.kind[j] == 0) any_fluid = true;
      sum += rows.weight_ij(i, k);
    }
    if (s.kind[i] == 0) {
      EXPECT_EQ(rows.has_fluid[i], 0) << i;
      continue;
    }
    EXPECT_EQ(rows.has_fluid[i] != 0, any_fluid) << i;
    if (any_fluid) {
      EXPECT_NEAR(sum, 1.0, 1e-14) << i;
      ++with_fluid;
    } else {
      EXPECT_EQ(sum, 0.0) << i;
      ++without;
    }
  }
  // The first layers under the water see fluid; the deep corners and the side walls well above
  // the water (ζ > depth + 3 dx) see none.
  EXPECT_GT(with_fluid, 0u);
  EXPECT_GT(without, 0u);
}

// After a change of fluid q (the clip of negative pressure), every wall with fluid neighbours takes
// their Shepard average again: q ≡ 7 in the fluid gives 7 there, walls out of reach keep theirs,
// and the fluid values are not touched.
TEST(WallBoundary, ExtrapolateToWallsRestoresTheNeumannRows) {
  const Tank t;
  const auto& s = t.s;
  const auto& rows = t.rows;
  std::vector<double> q(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) q[i] = s.kind[i] == 0 ? 7.0 : -1e7;
  extrapolate_to_walls(t.nl, s.kind, rows, q);
  std::size_t updated = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == 0) {
      EXPECT_EQ(q[i], 7.0) << i;
    } else if (rows.has_fluid[i]) {
      EXPECT_NEAR(q[i], 7.0, 1e-12) << i;
      ++updated;
    } else {
      EXPECT_EQ(q[i], -1e7) << i;
    }
  }
  EXPECT_GT(updated, 0u);
}

TEST(WallBoundary, WallVelocityMirrorsTheFluid) {
  const auto s = test::make_scheme_layout(0.05, 10, 6, 12);
  operators::NeighbourList nl(Kernel::from_spacing(s.dx));
  nl.build(s.xi, s.zeta);
  const auto side = classify_walls(s.xi, s.zeta, s.kind, s.x_min, s.x_max);
  const std::vector<double> dh(s.size(), 0.0);
  for (bool no_slip : {false, true}) {
    std::vector<double> u(s.size(), 0.0), v(s.size(), 0.0);
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == 0) u[i] = 0.3, v[i] = -0.2;
    WallExtrapolation weights;
    wall_extrapolation(nl, s.kind, weights);
    wall_velocity(nl, weights, side, dh, no_slip, u, v);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] == 0) {
        EXPECT_EQ(u[i], 0.3);
        continue;
      }
      bool sees_fluid = false;
      for (std::size_t k = nl.begin(i); k < nl.end(i); ++k)
        sees_fluid |= s.kind[static_cast<std::size_t>(nl.neighbours()[k])] == 0;
      double eu = 0, ev = 0;
      if (sees_fluid) {
        eu = -0.3, ev = 0.2;                                 // no slip, and corners
        if (!no_slip && side[i] == WallSide::bed) eu = 0.3;  // flat bed: v reversed
        if (!no_slip && (side[i] == WallSide::left || side[i] == WallSide::right))
          ev = -0.2;  // side walls: u reversed
      }
      EXPECT_NEAR(u[i], eu, 1e-14) << i << " no_slip " << no_slip;
      EXPECT_NEAR(v[i], ev, 1e-14) << i << " no_slip " << no_slip;
    }
  }
}

TEST(WallBoundary, WallVelocityOnASlopingBedReversesTheNormalComponent) {
  // A bed particle under fluid moving along the bed (v = h′u) keeps its velocity; one moving
  // along the bed normal gets it reversed. The physical normal is (−h′, 1)/√(1+h′²).
  const double dx = 0.05, slope = 0.4;
  const auto s = test::make_scheme_layout(dx, 10, 6, 12);
  operators::NeighbourList nl(Kernel::from_spacing(dx));
  nl.build(s.xi, s.zeta);
  const auto side = classify_walls(s.xi, s.zeta, s.kind, s.x_min, s.x_max);
  const std::vector<double> dh(s.size(), slope);
  const double c = 1 / std::sqrt(1 + slope * slope);
  for (double along : {1.0, 0.0}) {
    const double ux = along ? c : -slope * c, uy = along ? slope * c : c;
    std::vector<double> u(s.size(), 0.0), v(s.size(), 0.0);
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == 0) u[i] = ux, v[i] = uy;
    WallExtrapolation weights;
    wall_extrapolation(nl, s.kind, weights);
    wall_velocity(nl, weights, side, dh, false, u, v);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (side[i] != WallSide::bed || s.zeta[i] < -1.5 * dx) continue;
      EXPECT_NEAR(u[i], along ? ux : -ux, 1e-14) << i;
      EXPECT_NEAR(v[i], along ? uy : -uy, 1e-14) << i;
    }
  }
}

TEST(WallBoundary, ClassifyWallsWithALid) {
  // Above the lid's ζ: the lid inside the side walls, an (upper) corner beyond them; side walls
  // and the bed as without a lid.
  const std::vector<double> xi{0.5, 0.5, -0.1, 1.1, 0.5, -0.1, 1.1, 0.0, 0.5};
  const std::vector<double> zeta{0.2, 1.05, 0.95, 0.3, 1.2, 1.1, 1.05, 1.02, -0.1};
  const std::vector<std::int32_t> kind{0, 1, 1, 1, 2, 2, 2, 1, 1};
  const auto side = classify_walls(xi, zeta, kind, 0.0, 1.0, 1.0);
  const std::vector<WallSide> expected{WallSide::none,   WallSide::lid, WallSide::left,
                                       WallSide::right,  WallSide::lid, WallSide::corner,
                                       WallSide::corner, WallSide::lid, WallSide::bed};
  EXPECT_EQ(side, expected);
  // The default is an open top: nothing is a lid.
  for (const auto s : classify_walls(xi, zeta, kind, 0.0, 1.0)) EXPECT_NE(s, WallSide::lid);
}

TEST(WallBoundary, NoSlipLidMirrorsAboutItsVelocity) {
  // A closed box: the lid's no-slip mirror is u = 2U − ū, v = −v̄ (so the mean of fluid and wall,
  // at the lid, moves with it); every other wall still mirrors about rest.
  const double dx = 0.05, lid = 0.7;
  auto s = test::make_scheme_layout(dx, 10, 10, 10);
  for (long a = -s.layers; a < 10 + s.layers; ++a)
    for (int k = 0; k < s.layers; ++k) {
      s.xi.push_back((static_cast<double>(a) + 0.5) * dx);
      s.zeta.push_back(s.depth + (k + 0.5) * dx);
      s.volume.push_back(dx * dx);
      s.kind.push_back(a >= 0 && a < 10 && k == 0 ? 1 : 2);
    }
  operators::NeighbourList nl(Kernel::from_spacing(dx));
  nl.build(s.xi, s.zeta);
  const auto side = classify_walls(s.xi, s.zeta, s.kind, s.x_min, s.x_max, s.depth);
  const std::vector<double> dh(s.size(), 0.0);
  std::vector<double> u(s.size(), 0.0), v(s.size(), 0.0);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == 0) u[i] = 0.3, v[i] = -0.2;
  WallExtrapolation weights;
  wall_extrapolation(nl, s.kind, weights);
  wall_velocity(nl, weights, side, dh, true, u, v, lid);
  std::size_t lids = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == 0 || !weights.has_fluid[i]) continue;
    const bool is_lid = side[i] == WallSide::lid;
    lids += is_lid;
    EXPECT_NEAR(u[i], is_lid ? 2 * lid - 0.3 : -0.3, 1e-14) << i;
    EXPECT_NEAR(v[i], 0.2, 1e-14) << i;
  }
  EXPECT_GE(lids, 10u);
}

TEST(WallBoundary, ColourVolumeZeroesSideWallParticlesAboveTheWater) {
  const std::size_t nx = 10, nz = 6, rows = 12;
  const auto s = test::make_scheme_layout(0.05, nx, nz, rows);
  const auto side = classify_walls(s.xi, s.zeta, s.kind, s.x_min, s.x_max);
  std::vector<std::uint8_t> left, right;  // grown as needed, like the solver's
  std::vector<double> out(s.size(), -1.0);
  colour_volume(s.kind, side, s.xi, s.zeta, s.x_min, s.x_max, s.dx, s.volume, left, right, out);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool side_wall = side[i] == WallSide::left || side[i] == WallSide::right;
    const double expected = side_wall && s.zeta[i] > s.depth ? 0.0 : s.volume[i];
    EXPECT_EQ(out[i], expected) << i << " at zeta " << s.zeta[i];
  }
  // Lower the water next to the right wall only: the right wall dries above it, the left does not.
  auto t = s;
  for (std::size_t b = 3; b < nz; ++b)  // the two columns next to the wall pushed inwards
    for (std::size_t a : {nx - 2, nx - 1}) t.xi[t.fluid(a, b)] -= 4 * s.dx;
  colour_volume(t.kind, side, t.xi, t.zeta, t.x_min, t.x_max, t.dx, t.volume, left, right, out);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (side[i] == WallSide::right && t.zeta[i] > 3 * s.dx) {
      EXPECT_EQ(out[i], 0.0) << i;
    }
    if (side[i] == WallSide::right && t.zeta[i] < 3 * s.dx && t.zeta[i] > 0) {
      EXPECT_EQ(out[i], t.volume[i]) << i;
    }
    if (side[i] == WallSide::left && t.zeta[i] < s.depth) {
      EXPECT_EQ(out[i], t.volume[i]) << i;
    }
  }
}

}  // namespace
}  // namespace bfsph::solver
