// δr_i = −A h U Δt Σ_j V_j ∇w_ij (capped, tangential near the surface), u_i += δr_i·⟨∇u⟩_i:
// particle shifting with the Taylor velocity correction (Lind et al., JCP 231 (2012) 1499).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "operator_scene.hpp"
#include "scheme/free_surface.hpp"
#include "scheme/particle_shifting.hpp"

namespace bfsph::solver {
namespace {

// A tank of fluid with one particle pushed off its lattice site, so that its neighbours see a
// non-zero ∇C; the velocity is linear, u = a ξ + b ζ, which the corrected gradient reproduces.
struct Scene : test::OperatorScene {
  FreeSurface fs;
  std::vector<double> u, v, d_xi, d_zeta, a, b, c, d;
  Scene() : OperatorScene(test::make_scheme_layout(0.01, 20, 12, 16)) {
    s.xi[s.fluid(10, 6)] += 0.3 * s.dx;
    rebuild();
    fs.flag.assign(s.size(), 0);
    fs.normal_xi.assign(s.size(), 0.0);
    fs.normal_zeta.assign(s.size(), 0.0);
    for (std::size_t i = 0; i < s.size(); ++i) {
      u.push_back(s.kind[i] == 0 ? 0.5 * s.xi[i] - 2.0 * s.zeta[i] : 0.0);
      v.push_back(s.kind[i] == 0 ? 1.5 * s.xi[i] + 0.25 * s.zeta[i] : 0.0);
    }
    for (auto* f : {&d_xi, &d_zeta, &a, &b, &c, &d}) f->assign(s.size(), 0.0);
  }
  void shift(bool velocity_correction, double cap) {
    const ShiftingInputs in{s.kind, s.volume, 2.0, nl.kernel().h,
                            1.0,    1e-3,     cap, velocity_correction};
    particle_shifting(geometry.gradient(), fs, in, d_xi, d_zeta, u, v, a, b, c, d);
  }
};

TEST(ParticleShifting, TheVelocityCorrectionIsTheTaylorStepOfALinearField) {
  Scene sc;
  const auto u0 = sc.u, v0 = sc.v;
  sc.shift(true, 1.0);
  std::size_t shifted = 0, checked = 0;
  for (std::size_t i = 0; i < sc.s.size(); ++i) {
    if (sc.s.kind[i] != 0) {
      EXPECT_EQ(sc.d_xi[i], 0.0);
      continue;
    }
    shifted += std::hypot(sc.d_xi[i], sc.d_zeta[i]) > 1e-9 * sc.s.dx ? 1 : 0;
    // Exact where every neighbour carries the linear field (the walls hold u = 0).
    bool all_fluid = !sc.geometry.gradient().fallback()[i];
    for (std::size_t k = sc.nl.begin(i); k < sc.nl.end(i); ++k)
      all_fluid = all_fluid && sc.s.kind[static_cast<std::size_t>(sc.nl.neighbours()[k])] == 0;
    if (!all_fluid) continue;
    ++checked;
    EXPECT_NEAR(sc.u[i], u0[i] + 0.5 * sc.d_xi[i] - 2.0 * sc.d_zeta[i], 1e-12);
    EXPECT_NEAR(sc.v[i], v0[i] + 1.5 * sc.d_xi[i] + 0.25 * sc.d_zeta[i], 1e-12);
  }
  EXPECT_GT(shifted, 0u);
  EXPECT_GT(checked, 50u);
}

TEST(ParticleShifting, WithoutTheVelocityCorrectionOnlyThePositionsShift) {
  Scene with, without;
  const auto u0 = without.u, v0 = without.v;
  with.shift(true, 1.0);
  without.shift(false, 1.0);
  EXPECT_EQ(without.d_xi, with.d_xi);
  EXPECT_EQ(without.d_zeta, with.d_zeta);
  EXPECT_EQ(without.u, u0);
  EXPECT_EQ(without.v, v0);
  EXPECT_NE(with.u, u0);
}

TEST(ParticleShifting, NoStepIsLongerThanTheCap) {
  Scene sc;
  const double cap = 1e-7;
  sc.shift(true, cap);
  double longest = 0;
  for (std::size_t i = 0; i < sc.s.size(); ++i)
    longest = std::max(longest, std::hypot(sc.d_xi[i], sc.d_zeta[i]));
  EXPECT_LE(longest, cap * (1 + 1e-12));
  EXPECT_GT(longest, 0.5 * cap);
}

}  // namespace
}  // namespace bfsph::solver
