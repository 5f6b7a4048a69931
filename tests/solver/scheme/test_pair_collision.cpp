// The inelastic pair collision: a close, approaching fluid pair keeps its momentum, loses the
// approach speed down to −e times it along the line of centres, and keeps its tangential
// velocity; receding, distant and wall pairs are left alone.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scheme/pair_collision.hpp"

namespace bfsph::solver {
namespace {

struct Pair {
  std::vector<std::int32_t> kind{0, 0};
  std::vector<double> xi, zeta, y, volume, u, v, du, dv;
};

Pair make_pair(double dx, double sep_x, double sep_y, double bed_step) {
  Pair p;
  p.xi = {0.0, sep_x};
  // ζ is measured from the bed: a bed higher by bed_step under particle 1 puts it that much
  // higher in the physical plane than its ζ says.
  p.zeta = {0.5 * dx, 0.5 * dx + sep_y - bed_step};
  p.y = {0.5 * dx, 0.5 * dx + sep_y};
  p.volume = {dx * dx, dx * dx};
  p.du = p.dv = {0.0, 0.0};
  return p;
}

TEST(PairCollision, RemovesTheApproachAlongTheLineOfCentresAndKeepsMomentum) {
  const double dx = 0.01, e = 0.2;
  auto p = make_pair(dx, 0.24 * dx, 0.18 * dx, 0.05 * dx);  // 0.3 dx apart physically
  p.u = {1.0, -0.5};
  p.v = {0.3, 0.7};
  operators::NeighbourList nl(operators::Kernel::from_spacing(dx));
  nl.build(p.xi, p.zeta);
  const auto u0 = p.u, v0 = p.v;
  const CollisionInputs in{p.kind, p.y, p.volume, 0.5 * dx, e};
  EXPECT_EQ(pair_collision(nl, in, p.du, p.dv, p.u, p.v), 1u);
  const double nx = 0.8, ny = 0.6;  // (0.24, 0.18)/0.3
  const double w0 = (u0[1] - u0[0]) * nx + (v0[1] - v0[0]) * ny;
  ASSERT_LT(w0, 0);  // they approach
  EXPECT_NEAR((p.u[1] - p.u[0]) * nx + (p.v[1] - p.v[0]) * ny, -e * w0, 1e-14);
  EXPECT_NEAR(p.u[0] + p.u[1], u0[0] + u0[1], 1e-14);
  EXPECT_NEAR(p.v[0] + p.v[1], v0[0] + v0[1], 1e-14);
  for (int i = 0; i < 2; ++i)  // tangential velocity untouched
    EXPECT_NEAR(p.u[i] * ny - p.v[i] * nx, u0[i] * ny - v0[i] * nx, 1e-14) << i;
  const double k0 = u0[0] * u0[0] + v0[0] * v0[0] + u0[1] * u0[1] + v0[1] * v0[1];
  const double k1 = p.u[0] * p.u[0] + p.v[0] * p.v[0] + p.u[1] * p.u[1] + p.v[1] * p.v[1];
  EXPECT_LT(k1, k0);
}

TEST(PairCollision, LeavesRecedingDistantAndWallPairsAlone) {
  const double dx = 0.01;
  operators::NeighbourList nl(operators::Kernel::from_spacing(dx));
  auto run = [&](Pair& p) {
    nl.build(p.xi, p.zeta);
    const auto u0 = p.u, v0 = p.v;
    const CollisionInputs in{p.kind, p.y, p.volume, 0.5 * dx, 0.2};
    EXPECT_EQ(pair_collision(nl, in, p.du, p.dv, p.u, p.v), 0u);
    EXPECT_EQ(p.u, u0);
    EXPECT_EQ(p.v, v0);
  };
  auto receding = make_pair(dx, 0.3 * dx, 0.0, 0.0);
  receding.u = {-1.0, 1.0};
  receding.v = {0.0, 0.0};
  run(receding);
  // 0.45 dx apart in ζ but 0.55 dx in the physical plane, over a bed that rises under particle 1.
  auto distant = make_pair(dx, 0.0, 0.55 * dx, 0.1 * dx);
  distant.u = {0.0, 0.0};
  distant.v = {1.0, -1.0};
  run(distant);
  auto wall = make_pair(dx, 0.3 * dx, 0.0, 0.0);
  wall.kind = {0, 1};
  wall.u = {1.0, 0.0};
  wall.v = {0.0, 0.0};
  run(wall);
}

}  // namespace
}  // namespace bfsph::solver
