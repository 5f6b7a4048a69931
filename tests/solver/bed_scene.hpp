// A jittered lattice in (ξ, ζ) over the curved bed h = 0.1 sin 2πx with its neighbour list,
// SPH(2) geometry and transformed operators: the scene of the transformed-operator tests.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "operators/sph2_geometry.hpp"
#include "operators/transformed_operators.hpp"
#include "particle_lattice.hpp"

namespace bfsph::operators {

inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline double bed(double x) {
  return 0.1 * std::sin(kTwoPi * x);
}
inline double bed_dh(double x) {
  return 0.1 * kTwoPi * std::cos(kTwoPi * x);
}
inline double bed_d2h(double x) {
  return -0.1 * kTwoPi * kTwoPi * std::sin(kTwoPi * x);
}

struct BedScene {
  test::ParticleSet particles;
  NeighbourList nl;
  Sph2Geometry geometry;
  TransformedOperators ops;
  std::vector<double> dh, d2h;
  std::vector<std::size_t> interior;

  BedScene(std::size_t n_side, double jitter, FirstDerivative first) {
    const double dx = 1.0 / static_cast<double>(n_side);
    particles = test::make_lattice(n_side, n_side, dx, jitter, 99);
    nl.set_kernel(Kernel::from_spacing(dx));
    nl.build(particles.xi, particles.zeta);
    geometry.update(nl, particles.volume);
    for (double x : particles.xi) {
      dh.push_back(bed_dh(x));
      d2h.push_back(bed_d2h(x));
    }
    ops.update(geometry, dh, d2h, first);
    interior = test::inside(particles, 0.3, 0.7);
  }
  std::vector<double> sample(const auto& f) const {
    std::vector<double> v(particles.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = f(particles.xi[i], particles.zeta[i]);
    return v;
  }
};

}  // namespace bfsph::operators
