// The motion clamp: a fluid particle that would cross the bed is put back dx/10 above it and keeps
// only its bed-tangent velocity, removed orthogonally, so the clamp can only take kinetic energy.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scheme/particle_motion.hpp"

namespace bfsph::solver {
namespace {

Constants flume() {
  Constants c;
  c.dx = 0.01;
  c.x_min = 0;
  c.x_max = 1;
  c.height = 0.5;
  return c;
}

TEST(MoveParticles, ABedCrossingKeepsOnlyTheTangentVelocityAndLosesEnergy) {
  const auto c = flume();
  const double dt = 0.01;
  // 0: horizontal into an upslope h′ = 0.9 (setting v = h′u would give it 0.9 m/s upward for
  // nothing); 1: straight down onto a downslope; 2: sliding down along it, above the bed.
  const std::vector<std::int32_t> kind{0, 0, 0};
  const std::vector<double> dh{0.9, -0.5, -0.5}, none(3, 0.0);
  std::vector<double> xi{0.5, 0.5, 0.5}, zeta{0.002, 0.002, 0.05};
  std::vector<double> u{1.0, 0.0, 1.0}, v{0.0, -1.0, -0.5};
  const auto u0 = u, v0 = v, zeta0 = zeta;
  const auto r = move_particles(kind, dh, none, none, c, dt, xi, zeta, u, v);
  EXPECT_EQ(r.wall_corrections, 2u);
  EXPECT_EQ(r.escaped, -1);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_DOUBLE_EQ(zeta[i], 0.1 * c.dx) << i;
    EXPECT_NEAR(v[i] - dh[i] * u[i], 0.0, 1e-15) << i;  // slides along the bed
    const double t = 1 / std::sqrt(1 + dh[i] * dh[i]);   // tangent (t, h′t)
    EXPECT_NEAR(u[i] * t + v[i] * dh[i] * t, u0[i] * t + v0[i] * dh[i] * t, 1e-15) << i;
    EXPECT_LT(u[i] * u[i] + v[i] * v[i], u0[i] * u0[i] + v0[i] * v0[i]) << i;
  }
  EXPECT_NEAR(u[0], 1 / (1 + 0.81), 1e-15);  // (u + h′v)/(1 + h′²)
  EXPECT_EQ(u[2], u0[2]);
  EXPECT_EQ(v[2], v0[2]);
  EXPECT_DOUBLE_EQ(zeta[2], zeta0[2] + dt * (v0[2] - dh[2] * u0[2]));
}

TEST(MoveParticles, ASideWallStopsTheVelocityIntoIt) {
  const auto c = flume();
  const std::vector<std::int32_t> kind{0, 0};
  const std::vector<double> dh(2, 0.0), none(2, 0.0);
  std::vector<double> xi{0.0005, 0.9995}, zeta{0.1, 0.1}, u{-1.0, 1.0}, v{0.3, 0.3};
  const auto r = move_particles(kind, dh, none, none, c, 0.01, xi, zeta, u, v);
  EXPECT_EQ(r.wall_corrections, 2u);
  EXPECT_DOUBLE_EQ(xi[0], 0.1 * c.dx);
  EXPECT_DOUBLE_EQ(xi[1], 1 - 0.1 * c.dx);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(u[1], 0.0);
  EXPECT_EQ(v[0], 0.3);
}

}  // namespace
}  // namespace bfsph::solver
