// ⟨∇²φ⟩_i = 2 Σ_j V_j φ_ij (r_ij·∇w_ij)/|r_ij|² — the standard SPH Laplacian, a baseline only.
// Morris, Fox & Zhu, J. Comput. Phys. 136 (1997) 214–226 (not consistent on disordered particles).
#include "operators/morris_laplacian.hpp"

#include <cstdint>
#include <stdexcept>

#include "operators/rewritten_buffer.hpp"
#include "operators/stencil.hpp"

namespace bfsph::operators {

void MorrisLaplacian::compute(const NeighbourList& nl, std::span<const double> volume) {
  if (volume.size() != nl.particle_count())
    throw std::invalid_argument("MorrisLaplacian: volume size mismatch");
  nl_ = &nl;
  resize_for_overwrite(weight_ij_, nl.pair_count());
  const auto neighbours = nl.neighbours();
  const auto dw_xi = nl.dw_xi_ij(), dw_zeta = nl.dw_zeta_ij();
  const auto n = static_cast<std::int64_t>(nl.particle_count());
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k)
      weight_ij_[k] = morris_weight_ij(volume[neighbours[k]], nl.xi_ij(i, k), nl.zeta_ij(i, k),
                                       nl.distance_ij(i, k), dw_xi[k], dw_zeta[k]);
  }
}

void MorrisLaplacian::apply(std::span<const double> phi, std::span<double> laplacian) const {
  if (nl_ == nullptr) throw std::logic_error("MorrisLaplacian::apply before compute");
  apply_stencil(*nl_, weight_ij_, phi, laplacian);
}

}  // namespace bfsph::operators
