// The corrector's pressure gradient: about its own value it is the plain stencil (exact for a
// linear q); a PPE particle whose q is a spike above all fluid neighbours takes its gradient about
// their maximum, so the spike no longer pushes it; surface particles are never limited.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "operators/neighbour_list.hpp"
#include "operators/sph2_geometry.hpp"
#include "operators/transformed_operators.hpp"
#include "scheme/corrector.hpp"
#include "scheme_layout.hpp"

namespace bfsph::solver {
namespace {

struct Lattice {
  test::SchemeLayout s;
  operators::NeighbourList nl;
  operators::Sph2Geometry geometry;
  operators::TransformedOperators ops;
  std::vector<std::int32_t> surface;
  Lattice()
      : s(test::make_scheme_layout(0.05, 12, 8, 12)), nl(operators::Kernel::from_spacing(0.05)) {
    nl.build(s.xi, s.zeta);
    geometry.update(nl, s.volume);
    const std::vector<double> dh(s.size(), 0.2), d2h(s.size(), 0.1);
    ops.update(geometry, dh, d2h);
    surface.assign(s.size(), 0);
    for (std::size_t a = 0; a < s.nx; ++a) surface[s.fluid(a, s.nz - 1)] = 1;
  }
};

TEST(Corrector, LinearFieldIsNotLimitedInsideAndTheGradientIsExact) {
  const Lattice l;
  const auto n = l.s.size();
  std::vector<double> q(n), centre(n), gx(n), gy(n);
  // A linear field in physical coordinates y = ζ + h(ξ), h = 0.2 ξ.
  for (std::size_t i = 0; i < n; ++i) q[i] = 3 * l.s.xi[i] + 7 * (l.s.zeta[i] + 0.2 * l.s.xi[i]);
  extremum_centre(l.nl, l.s.kind, l.surface, q, centre);
  l.ops.gradient_about(q, centre, gx, gy);
  const auto i = l.s.fluid(6, 4);
  EXPECT_EQ(centre[i], q[i]);
  EXPECT_NEAR(gx[i], 3.0, 1e-9);
  EXPECT_NEAR(gy[i], 7.0, 1e-9);
  // The top-right surface particle is the field's maximum among its neighbours: not limited.
  const auto corner = l.s.fluid(l.s.nx - 1, l.s.nz - 1);
  EXPECT_EQ(centre[corner], q[corner]);
}

TEST(Corrector, ASpikeTakesItsGradientAboutTheHighestFluidNeighbour) {
  const Lattice l;
  const auto n = l.s.size();
  std::vector<double> q(n, 5.0), centre(n), gx(n), gy(n), gx_plain(n), gy_plain(n);
  const auto i = l.s.fluid(6, 5), j = l.s.fluid(7, 5);
  q[i] = 1e4;
  q[j] = 6.0;
  for (std::size_t k = 0; k < n; ++k)
    if (l.s.kind[k] != 0) q[k] = 5e3;  // walls out of the bounds
  extremum_centre(l.nl, l.s.kind, l.surface, q, centre);
  EXPECT_EQ(centre[i], 6.0);
  EXPECT_EQ(centre[j], 6.0);  // below its spike neighbour, above the others: inside its bounds
  // A particle below all its fluid neighbours is lifted to their minimum.
  std::vector<double> hole(n, 5.0);
  hole[i] = -1e4;
  extremum_centre(l.nl, l.s.kind, l.surface, hole, centre);
  EXPECT_EQ(centre[i], 5.0);
}

}  // namespace
}  // namespace bfsph::solver
