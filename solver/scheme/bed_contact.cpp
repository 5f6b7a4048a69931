#include "scheme/bed_contact.hpp"

namespace bfsph::solver {

std::size_t bed_contact(std::span<const std::int32_t> kind, std::span<const std::int32_t> surface,
                        std::span<const double> zeta, std::span<const double> dh, double contact,
                        std::span<double> u, std::span<double> v) {
  std::size_t touched = 0;
#pragma omp parallel for schedule(static) reduction(+ : touched)
  for (std::size_t i = 0; i < kind.size(); ++i) {
    if (kind[i] != 0 || !surface[i] || zeta[i] >= contact) continue;
    if (v[i] - dh[i] * u[i] >= 0) continue;  // u·n ≥ 0: not moving into the bed
    remove_bed_normal_velocity(dh[i], u[i], v[i]);
    ++touched;
  }
  return touched;
}

}  // namespace bfsph::solver
