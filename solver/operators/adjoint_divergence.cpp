// D̃_i u = u_i·Σ_j a_ij + Σ_j V_j u_j·J_j L_j ∇w_ij = −(Gᵀu)_i in ⟨f, g⟩ = Σ_i V_i f_i g_i,
// with G the transformed corrected gradient (Bonet & Lok, CMAME 1999; Cummins & Rudman, JCP 1999).
#include "operators/adjoint_divergence.hpp"

#include <stdexcept>

namespace bfsph::operators {

void adjoint_divergence(const TransformedOperators& ops,
                        std::span<const Eigen::Matrix2d> correction, std::span<const double> dh,
                        std::span<const double> volume, std::span<const std::int32_t> kind,
                        std::span<const double> u, std::span<const double> v,
                        std::span<double> div) {
  const NeighbourList& nl = ops.neighbours();
  const std::size_t n = nl.particle_count();
  if (correction.size() != n || dh.size() != n || volume.size() != n || kind.size() != n ||
      u.size() != n || v.size() != n || div.size() != n)
    throw std::invalid_argument("adjoint_divergence: size mismatch");
  const auto offsets = nl.offsets();
  const auto neighbours = nl.neighbours();
  const auto dw_xi = nl.dw_xi_ij(), dw_zeta = nl.dw_zeta_ij();
  const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < ni; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    double sum_x = 0.0, sum_y = 0.0, inflow = 0.0;
    for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const auto a_ij = ops.gradient_ij(i, k);
      sum_x += a_ij[0];
      sum_y += a_ij[1];
      const auto j = static_cast<std::size_t>(neighbours[k]);
      if (kind[j] != 0) continue;
      // j's weight towards i is V_i J_j L_j ∇w_ji with ∇w_ji = −∇w_ij: the pair is read from i's
      // row, so no reverse index is needed.
      const Eigen::Matrix2d& l = correction[j];
      const double g_xi = l(0, 0) * dw_xi[k] + l(0, 1) * dw_zeta[k];
      const double g_zeta = l(1, 0) * dw_xi[k] + l(1, 1) * dw_zeta[k];
      inflow += volume[j] * (u[j] * (g_xi - dh[j] * g_zeta) + v[j] * g_zeta);
    }
    // A wall particle's own velocity is not corrected, so only the fluid's flux into it counts.
    div[i] = kind[i] == 0 ? u[i] * sum_x + v[i] * sum_y + inflow : inflow;
  }
}

}  // namespace bfsph::operators
