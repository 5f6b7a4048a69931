// Test particle sets: square lattices in (ξ, ζ), optionally jittered by a seeded uniform ±j·dx.
// Shared by the operator tests; volumes are dx² (det J = 1).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace bfsph::test {

struct ParticleSet {
  double dx = 0.0;
  std::vector<double> xi, zeta, volume;
  std::size_t size() const { return xi.size(); }
};

// nx × nz particles at (x0 + (a + ½)dx, z0 + (b + ½)dx) plus uniform jitter in ±jitter·dx.
inline ParticleSet make_lattice(std::size_t nx, std::size_t nz, double dx, double jitter,
                                std::uint64_t seed = 12345, double x0 = 0.0, double z0 = 0.0) {
  ParticleSet p;
  p.dx = dx;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter * dx, jitter * dx);
  for (std::size_t b = 0; b < nz; ++b)
    for (std::size_t a = 0; a < nx; ++a) {
      const double jx = jitter > 0.0 ? u(rng) : 0.0;
      const double jz = jitter > 0.0 ? u(rng) : 0.0;
      p.xi.push_back(x0 + (static_cast<double>(a) + 0.5) * dx + jx);
      p.zeta.push_back(z0 + (static_cast<double>(b) + 0.5) * dx + jz);
      p.volume.push_back(dx * dx);
    }
  return p;
}

// Particles at least `margin` inside the box [lo, hi]² see a full kernel support.
inline std::vector<std::size_t> inside(const ParticleSet& p, double lo, double hi) {
  std::vector<std::size_t> ids;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.xi[i] >= lo && p.xi[i] <= hi && p.zeta[i] >= lo && p.zeta[i] <= hi) ids.push_back(i);
  return ids;
}

}  // namespace bfsph::test
