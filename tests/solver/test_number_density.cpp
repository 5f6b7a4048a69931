// C_i = Σ_j V_j w_ij: the lattice constant C0 is what an interior particle of a finite lattice
// reads, and a normalised kernel makes it ≈ 1.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "operators/neighbour_list.hpp"
#include "operators/number_density.hpp"
#include "scheme_layout.hpp"

namespace bfsph::operators {
namespace {

// C of the centre particle of a (2m+1)² lattice, with the neighbour list the solver uses.
double centre_density(const Kernel& kernel, double dx, int m) {
  std::vector<double> xi, zeta, volume;
  for (int b = -m; b <= m; ++b)
    for (int a = -m; a <= m; ++a) {
      xi.push_back(0.3 + a * dx);
      zeta.push_back(0.7 + b * dx);
      volume.push_back(dx * dx);
    }
  NeighbourList nl(kernel);
  nl.build(xi, zeta);
  std::vector<double> c(xi.size());
  number_density(nl, volume, c);
  return c[xi.size() / 2];
}

TEST(NumberDensity, LatticeConstantMatchesAnInteriorParticle) {
  for (double dx : {0.02, 0.005}) {
    for (double ratio : {1.2, 1.5, 2.0}) {
      const auto kernel = Kernel::from_spacing(dx, KernelKind::wendland_c2, ratio);
      const double c0 = lattice_number_density(kernel, dx);
      const int m = static_cast<int>(std::ceil(kernel.support_radius() / dx)) + 2;
      EXPECT_NEAR(centre_density(kernel, dx, m), c0, 1e-12 * c0) << dx << " " << ratio;
    }
    const auto quintic = Kernel::from_spacing(dx, KernelKind::quintic_spline, 1.5);
    const double c0 = lattice_number_density(quintic, dx);
    EXPECT_NEAR(centre_density(quintic, dx, 8), c0, 1e-12 * c0) << dx;
  }
}

TEST(NumberDensity, NormalisedKernelsGiveAboutOne) {
  // Σ dx² w ≈ ∫ w dA = 1: at h = 1.5 dx the lattice quadrature reads 1.005 for Wendland C2.
  for (double dx : {1.0, 0.01}) {
    EXPECT_NEAR(lattice_number_density(Kernel::from_spacing(dx), dx), 1.0, 1e-2) << dx;
    EXPECT_NEAR(lattice_number_density(Kernel::from_spacing(dx, KernelKind::quintic_spline), dx),
                1.0, 1e-2)
        << dx;
  }
  // ... and tends to 1 as the support holds more particles.
  EXPECT_NEAR(lattice_number_density(Kernel::from_spacing(1.0, KernelKind::wendland_c2, 3.0), 1.0),
              1.0, 5e-4);
  // Scale-free: the same for every dx at a fixed h/dx.
  EXPECT_NEAR(lattice_number_density(Kernel::from_spacing(0.01), 0.01),
              lattice_number_density(Kernel::from_spacing(3.0), 3.0), 1e-12);
}

TEST(NumberDensity, SurfaceAndBedParticles) {
  // Over a bed of fixed particles, the bottom fluid row reads the full lattice value; the top
  // row, with air above, reads less.
  const auto s = test::make_scheme_layout(0.02, 12, 8, 12);
  const auto kernel = Kernel::from_spacing(s.dx);
  NeighbourList nl(kernel);
  nl.build(s.xi, s.zeta);
  std::vector<double> c(s.size());
  number_density(nl, s.volume, c);
  const double c0 = lattice_number_density(kernel, s.dx);
  for (std::size_t a = 3; a + 3 < s.nx; ++a) {
    EXPECT_NEAR(c[s.fluid(a, 0)], c0, 1e-12) << a;
    EXPECT_NEAR(c[s.fluid(a, 3)], c0, 1e-12) << a;
    EXPECT_LT(c[s.fluid(a, s.nz - 1)], 0.8 * c0) << a;
  }
}

TEST(NumberDensity, InteriorErrorIsZeroOnTheLatticeAndPositiveWhenSqueezed) {
  // The interior mean skips the top rows (surface particles and those within a support of one):
  // on the lattice it is 0 to rounding; squeezed to 0.9 dx vertically it reads ≈ +11 %.
  for (double squeeze : {1.0, 0.9}) {
    auto s = test::make_scheme_layout(0.02, 16, 12, 16);
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == 0) s.zeta[i] *= squeeze;
    const auto kernel = Kernel::from_spacing(s.dx);
    NeighbourList nl(kernel);
    nl.build(s.xi, s.zeta);
    std::vector<double> c(s.size());
    number_density(nl, s.volume, c);
    std::vector<std::int32_t> surface(s.size(), 0);
    for (std::size_t a = 0; a < s.nx; ++a) surface[s.fluid(a, s.nz - 1)] = 1;
    const double c0 = lattice_number_density(kernel, s.dx);
    const double error = mean_interior_density_error(nl, s.kind, surface, c, c0);
    if (squeeze == 1.0) {
      EXPECT_NEAR(error, 0.0, 1e-12);
    } else {
      EXPECT_GT(error, 0.05);
      EXPECT_LT(error, 0.15);
    }
  }
  // Nothing interior: NaN, not 0.
  auto s = test::make_scheme_layout(0.02, 4, 2, 4);
  NeighbourList nl(Kernel::from_spacing(s.dx));
  nl.build(s.xi, s.zeta);
  std::vector<double> c(s.size(), 1.0);
  std::vector<std::int32_t> surface(s.size(), 0);
  for (std::size_t i = 0; i < s.size(); ++i) surface[i] = s.kind[i] == 0;
  EXPECT_TRUE(std::isnan(mean_interior_density_error(nl, s.kind, surface, c, 1.0)));
}

}  // namespace
}  // namespace bfsph::operators
