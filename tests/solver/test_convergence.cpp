// ‖⟨∇²φ⟩ − ∇²φ‖₂/‖∇²φ‖₂, φ = sin 2πx cos 2πy: SPH(2) converges on jittered particles, Morris not.
// SPH(2): Fujioka, Tsuji, Mitsume & Asai; baseline: Morris, Fox & Zhu 1997; docs/method.md.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "operators/morris_laplacian.hpp"
#include "operators/sph2_geometry.hpp"
#include "particle_lattice.hpp"

namespace bfsph::operators {
namespace {

struct Errors {
  double sph2_lap, sph2_grad, sph2_mixed, morris_lap;
};

// The benchmark's problem at reduced size: unit square, error over 0.25 ≤ x, y ≤ 0.75.
Errors errors(std::size_t n_side, double jitter) {
  const double dx = 1.0 / static_cast<double>(n_side), k = 2.0 * std::numbers::pi;
  const auto p = test::make_lattice(n_side, n_side, dx, jitter, 20240601);
  NeighbourList nl(Kernel::from_spacing(dx));
  nl.build(p.xi, p.zeta);
  Sph2Geometry geometry;
  geometry.update(nl, p.volume);
  MorrisLaplacian morris;
  morris.compute(nl, p.volume);
  const std::size_t n = p.size();
  std::vector<double> phi(n), gx(n), gz(n), xx(n), zz(n), xz(n), ml(n);
  for (std::size_t i = 0; i < n; ++i) phi[i] = std::sin(k * p.xi[i]) * std::cos(k * p.zeta[i]);
  geometry.gradient().apply(phi, gx, gz);
  geometry.second_derivatives().apply(phi, xx, zz, xz);
  morris.apply(phi, ml);
  double el = 0, nl2 = 0, eg = 0, ng = 0, em = 0, nm = 0, eml = 0;
  for (std::size_t i : test::inside(p, 0.25, 0.75)) {
    const double x = p.xi[i], y = p.zeta[i];
    const double lap = -2 * k * k * std::sin(k * x) * std::cos(k * y);
    const double ex = k * std::cos(k * x) * std::cos(k * y),
                 ey = -k * std::sin(k * x) * std::sin(k * y);
    const double mixed = -k * k * std::cos(k * x) * std::sin(k * y);
    el += std::pow(xx[i] + zz[i] - lap, 2);
    nl2 += lap * lap;
    eml += std::pow(ml[i] - lap, 2);
    eg += std::pow(gx[i] - ex, 2) + std::pow(gz[i] - ey, 2);
    ng += ex * ex + ey * ey;
    em += std::pow(xz[i] - mixed, 2);
    nm += mixed * mixed;
  }
  return {std::sqrt(el / nl2), std::sqrt(eg / ng), std::sqrt(em / nm), std::sqrt(eml / nl2)};
}

TEST(Convergence, Sph2LaplacianOnJitteredLattice) {
  const Errors coarse = errors(20, 0.2), fine = errors(40, 0.2);
  const double order = std::log2(coarse.sph2_lap / fine.sph2_lap);
  RecordProperty("lap_l2_dx20", std::to_string(coarse.sph2_lap));
  RecordProperty("lap_l2_dx40", std::to_string(fine.sph2_lap));
  std::cout << "jittered SPH(2) lap " << coarse.sph2_lap << " -> " << fine.sph2_lap << " (order "
            << order << "), Morris " << coarse.morris_lap << " -> " << fine.morris_lap << "\n";
  EXPECT_GE(order, 1.3);
  EXPECT_LE(fine.sph2_lap, 2.0e-2);  // reference 1.2e-2
  EXPECT_LT(fine.sph2_grad, coarse.sph2_grad);
  EXPECT_LT(fine.sph2_mixed, coarse.sph2_mixed);
  // The point of the exercise: the standard Laplacian does not converge on disordered particles.
  EXPECT_GT(fine.morris_lap, coarse.morris_lap);
  EXPECT_GT(fine.morris_lap, 10.0 * fine.sph2_lap);
}

TEST(Convergence, Sph2LaplacianOnRegularLatticeIsSecondOrder) {
  const Errors coarse = errors(20, 0.0), fine = errors(40, 0.0);
  const double order = std::log2(coarse.sph2_lap / fine.sph2_lap);
  std::cout << "regular SPH(2) lap " << coarse.sph2_lap << " -> " << fine.sph2_lap << " (order "
            << order << ")\n";
  EXPECT_GE(order, 1.8);
  EXPECT_GE(std::log2(coarse.sph2_grad / fine.sph2_grad), 1.8);
}

}  // namespace
}  // namespace bfsph::operators
