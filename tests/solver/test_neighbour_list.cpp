// S_i = { j ≠ i : |r_j − r_i| < support } from the cell list equals the brute-force set.
// Cell-linked list in (ξ, ζ) (docs/method.md); also checks cached r_ij, |r_ij|, ∇w_ij and reuse.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "operators/neighbour_list.hpp"

namespace bfsph::operators {
namespace {

TEST(NeighbourList, MatchesBruteForceOnRandomParticles) {
  for (KernelKind kind : {KernelKind::wendland_c2, KernelKind::quintic_spline}) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> ux(-0.3, 1.7), uz(0.0, 0.6);
    const std::size_t n = 1500;
    std::vector<double> xi(n), zeta(n);
    for (std::size_t i = 0; i < n; ++i) {
      xi[i] = ux(rng);
      zeta[i] = uz(rng);
    }
    xi[10] = xi[11];  // a coincident pair must not break anything
    zeta[10] = zeta[11];
    const Kernel kernel = Kernel::from_spacing(0.03, kind);
    NeighbourList nl(kernel);
    nl.build(xi, zeta);
    ASSERT_EQ(nl.particle_count(), n);
    const double cutoff = kernel.support_radius();
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::int32_t> expected;
      for (std::size_t j = 0; j < n; ++j) {
        const double dx = xi[j] - xi[i], dz = zeta[j] - zeta[i];
        if (j != i && dx * dx + dz * dz < cutoff * cutoff)
          expected.push_back(static_cast<std::int32_t>(j));
      }
      pairs += expected.size();
      std::vector<std::int32_t> got;
      for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
        const auto j = nl.neighbours()[k];
        got.push_back(j);
        const double dx = xi[j] - xi[i], dz = zeta[j] - zeta[i];
        EXPECT_DOUBLE_EQ(nl.xi_ij(i, k), dx);
        EXPECT_DOUBLE_EQ(nl.zeta_ij(i, k), dz);
        EXPECT_NEAR(nl.distance_ij(i, k), std::hypot(dx, dz), 1e-15);
        const auto g = kernel.gradient_ij(dx, dz);
        EXPECT_NEAR(nl.dw_xi_ij()[k], g[0], 1e-12 * std::abs(kernel.dr(kernel.h)));
        EXPECT_NEAR(nl.dw_zeta_ij()[k], g[1], 1e-12 * std::abs(kernel.dr(kernel.h)));
      }
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, expected) << "particle " << i;
    }
    EXPECT_EQ(nl.pair_count(), pairs);
  }
}

struct Positions {
  std::vector<double> xi, zeta;
};

// n particles uniformly at random in the unit square.
Positions random_unit_square(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Positions p{std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    p.xi[i] = u(rng);
    p.zeta[i] = u(rng);
  }
  return p;
}

TEST(NeighbourList, RebuildReusesBuffersAndIsDeterministic) {
  auto [xi, zeta] = random_unit_square(2000, 3);
  NeighbourList nl(Kernel::from_spacing(0.02));
  nl.build(xi, zeta);
  const std::size_t growths = nl.buffer_growths();
  const std::vector<std::int32_t> first(nl.neighbours().begin(), nl.neighbours().end());
  // Small motion keeps the pair count roughly constant; shrinking must never allocate.
  for (int step = 0; step < 3; ++step) {
    nl.build(xi, zeta);
    EXPECT_EQ(nl.buffer_growths(), growths);
  }
  EXPECT_TRUE(std::equal(first.begin(), first.end(), nl.neighbours().begin()));
  std::vector<double> fewer_xi(xi.begin(), xi.begin() + 1000),
      fewer_zeta(zeta.begin(), zeta.begin() + 1000);
  nl.build(fewer_xi, fewer_zeta);
  EXPECT_EQ(nl.buffer_growths(), growths);
}

TEST(NeighbourList, AFewMorePairsThanLastStepDoNotReallocate) {
  // A compressing flow: each rebuild finds a few more pairs than the last. The pair arrays keep
  // headroom instead of reallocating (and copying) on every new maximum.
  auto [xi, zeta] = random_unit_square(4000, 5);
  NeighbourList nl(Kernel::from_spacing(0.02));
  nl.build(xi, zeta);
  const std::size_t growths = nl.buffer_growths(), first_pairs = nl.pair_count();
  for (int step = 0; step < 4; ++step) {
    for (auto& z : zeta) z *= 0.99;  // 1 % closer in ζ: about 1 % more pairs per step
    nl.build(xi, zeta);
  }
  EXPECT_GT(nl.pair_count(), first_pairs);
  EXPECT_LT(nl.pair_count(), first_pairs + first_pairs / 8);
  EXPECT_EQ(nl.buffer_growths(), growths);
}

TEST(NeighbourList, EmptyAndSingleParticle) {
  NeighbourList nl(Kernel::from_spacing(0.1));
  nl.build({}, {});
  EXPECT_EQ(nl.particle_count(), 0u);
  EXPECT_EQ(nl.pair_count(), 0u);
  const std::vector<double> one{0.5};
  nl.build(one, one);
  EXPECT_EQ(nl.particle_count(), 1u);
  EXPECT_EQ(nl.pair_count(), 0u);
}

TEST(NeighbourList, RejectsBadInput) {
  NeighbourList nl(Kernel::from_spacing(0.1));
  const std::vector<double> a{0.0, 1.0}, b{0.0};
  EXPECT_THROW(nl.build(a, b), std::invalid_argument);
  const std::vector<double> nan{0.0, std::nan("")};
  EXPECT_THROW(nl.build(nan, a), std::invalid_argument);
  const std::vector<double> far{0.0, 1e12};
  EXPECT_THROW(nl.build(far, far), std::runtime_error);
}

}  // namespace
}  // namespace bfsph::operators
