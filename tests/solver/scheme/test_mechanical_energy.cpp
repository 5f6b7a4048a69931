// E = Σ ρV(|u|²/2 + g(y − y_ref)) over the fluid only, and the potential energy of a
// displacement a + b c: closed forms on three particles, one of them a wall particle.
#include <gtest/gtest.h>

#include <vector>

#include "scheme/mechanical_energy.hpp"

namespace bfsph::solver {
namespace {

const std::vector<std::int32_t> kind{0, 1, 0};
const std::vector<double> volume{2e-4, 5e-4, 1e-4};

TEST(MechanicalEnergy, KineticCountsFluidOnly) {
  const std::vector<double> u{3, 100, 0}, v{4, 100, -2};
  // ½ ρ (2e-4 · 25 + 1e-4 · 4): the wall particle's velocity is a boundary value, not mass.
  EXPECT_DOUBLE_EQ(kinetic_energy(kind, volume, 1000, u, v), 0.5 * 1000 * (2e-4 * 25 + 1e-4 * 4));
}

TEST(MechanicalEnergy, PotentialIsAboveTheReference) {
  const std::vector<double> y{0.5, -3, 0.2};
  EXPECT_DOUBLE_EQ(potential_energy(kind, volume, 1000, 9.81, y, 0.1),
                   1000 * 9.81 * (2e-4 * 0.4 + 1e-4 * 0.1));
}

TEST(MechanicalEnergy, DisplacementCarriesPotentialEnergy) {
  // A shift δζ + h′ δξ: ζ up 0.01 on the first, and 0.02 along a slope h′ = 0.5 on the third.
  const std::vector<double> d_zeta{0.01, 7, 0}, dh{0, 7, 0.5}, d_xi{0, 7, 0.02};
  EXPECT_DOUBLE_EQ(potential_energy_change(kind, volume, 1000, 9.81, d_zeta, dh, d_xi),
                   1000 * 9.81 * (2e-4 * 0.01 + 1e-4 * 0.01));
  // An advection Δt v alone.
  EXPECT_DOUBLE_EQ(potential_energy_change(kind, volume, 1000, 9.81, d_zeta, {}, {}),
                   1000 * 9.81 * 2e-4 * 0.01);
}

TEST(MechanicalEnergy, BudgetSumsAndNamesItsTerms) {
  EnergyBudget b;
  b.pressure = 1.5;
  b.shifting = 0.25;
  b.wall_clamp = -0.5;
  EXPECT_DOUBLE_EQ(b.total(), 1.25);
  const auto text = b.describe();
  EXPECT_NE(text.find("pressure +1.5"), std::string::npos) << text;
  EXPECT_NE(text.find("wall clamp -0.5"), std::string::npos) << text;
}

}  // namespace
}  // namespace bfsph::solver
