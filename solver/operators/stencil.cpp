// ⟨Dφ⟩_i = Σ_j a_ij (φ_j − φ_i): every operator here is such a stencil over the neighbour list.
// Applying the stored weights is the only way an operator touches a field (docs/method.md).
#include "operators/stencil.hpp"

#include <cstdint>
#include <stdexcept>

namespace bfsph::operators {

void apply_stencil(const NeighbourList& nl, std::span<const double> a_ij,
                   std::span<const double> phi, std::span<double> out) {
  const std::size_t n = nl.particle_count();
  if (phi.size() != n || out.size() != n || a_ij.size() != nl.pair_count())
    throw std::invalid_argument("apply_stencil: field, output or weight size mismatch");
  const auto offsets = nl.offsets();
  const auto neighbours = nl.neighbours();
  const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ni; ++i) {
    const double phi_i = phi[i];
    double sum = 0.0;
    for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k)
      sum += a_ij[k] * (phi[neighbours[k]] - phi_i);
    out[i] = sum;
  }
}

}  // namespace bfsph::operators
