// The kinematic bed condition for surface particles: inside dx/2 of the bed a surface particle
// moving into it loses exactly its bed-normal velocity; everything else is left alone.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scheme/bed_contact.hpp"

namespace bfsph::solver {
namespace {

TEST(BedContact, RemovesOnlyTheNormalVelocityIntoTheBed) {
  const double slope = 0.5, dx = 0.04;
  // 0: surface, close, into the bed; 1: surface, close, moving away; 2: interior, close, into it;
  // 3: surface, farther than dx/2; 4: a wall particle.
  const std::vector<std::int32_t> kind{0, 0, 0, 0, 1}, surface{1, 1, 0, 1, 0};
  const std::vector<double> zeta{0.3 * dx, 0.3 * dx, 0.3 * dx, 0.6 * dx, -0.5 * dx};
  const std::vector<double> dh(5, slope);
  std::vector<double> u{2.0, 0.0, 2.0, 2.0, 2.0}, v{-1.0, 1.0, -1.0, -1.0, -1.0};
  const auto u0 = u, v0 = v;
  EXPECT_EQ(bed_contact(kind, surface, zeta, dh, 0.5 * dx, u, v), 1u);
  const double norm = std::sqrt(1 + slope * slope);
  const double nx = -slope / norm, ny = 1 / norm, tx = ny, ty = -nx;
  EXPECT_NEAR(u[0] * nx + v[0] * ny, 0.0, 1e-14);
  EXPECT_NEAR(u[0] * tx + v[0] * ty, u0[0] * tx + v0[0] * ty, 1e-14);
  EXPECT_NEAR(v[0] - slope * u[0], 0.0, 1e-14);  // dζ/dt = 0: it slides along the bed
  for (std::size_t i = 1; i < 5; ++i) {
    EXPECT_EQ(u[i], u0[i]) << i;
    EXPECT_EQ(v[i], v0[i]) << i;
  }
}

}  // namespace
}  // namespace bfsph::solver
