#include "scheme/bed_contact.hpp"

#include <cmath>

namespace bfsph::solver {

std::size_t bed_contact(std::span<const std::int32_t> kind, std::span<const std::int32_t> surface,
                        std::span<const double> zeta, std::span<const double> dh, double contact,
                        std::span<double> u, std::span<double> v) {
  std::size_t touched = 0;
#pragma omp parallel for schedule(static) reduction(+ : touched)
  for (std::size_t i = 0; i < kind.size(); ++i) {
    if (kind[i] != 0 || !surface[i] || zeta[i] >= contact) continue;
    const double norm = std::sqrt(1 + dh[i] * dh[i]);
    const double nx = -dh[i] / norm, ny = 1 / norm;
    const double un = u[i] * nx + v[i] * ny;
    if (un >= 0) continue;
    // Projecting out u_n n leaves dζ/dt = v − h′u = 0 exactly.
    u[i] -= un * nx;
    v[i] -= un * ny;
    ++touched;
  }
  return touched;
}

}  // namespace bfsph::solver
