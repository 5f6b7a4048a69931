// ⟨∇φ⟩_i = Σ_j V_j φ_ij L_i ∇w_ij,  L_i = [Σ_j V_j ∇w_ij ⊗ r_ij]⁻¹ (exact for linear fields).
// Fujioka, Tsuji, Mitsume & Asai, bottom-fitted SPH(2), eqs. (10)–(11); Bonet & Lok, CMAME 1999.
#include "operators/corrected_gradient.hpp"

#include <stdexcept>

#include "operators/matrix_condition.hpp"
#include "operators/stencil.hpp"

namespace bfsph::operators {

void CorrectedGradient::compute(const NeighbourList& nl, std::span<const double> volume,
                                const CorrectedGradientParameters& parameters) {
  const std::size_t n = nl.particle_count();
  if (volume.size() != n) throw std::invalid_argument("CorrectedGradient: volume size mismatch");
  nl_ = &nl;
  volume_.assign(volume.begin(), volume.end());
  correction_.resize(n);
  condition_.resize(n);
  fallback_.resize(n);

  const auto offsets = nl.offsets();
  const auto neighbours = nl.neighbours();
  const auto dw_xi = nl.dw_xi_ij(), dw_zeta = nl.dw_zeta_ij();
  std::size_t fallbacks = 0;
  const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) reduction(+ : fallbacks)
  for (std::int64_t i = 0; i < ni; ++i) {
    Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();  // Σ_j V_j ∇w_ij r_ijᵀ
    for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const double v = volume[neighbours[k]];
      const auto ik = static_cast<std::size_t>(i);
      const double xi_ij = nl.xi_ij(ik, k), zeta_ij = nl.zeta_ij(ik, k);
      moment(0, 0) += v * dw_xi[k] * xi_ij;
      moment(0, 1) += v * dw_xi[k] * zeta_ij;
      moment(1, 0) += v * dw_zeta[k] * xi_ij;
      moment(1, 1) += v * dw_zeta[k] * zeta_ij;
    }
    Eigen::Matrix2d l = Eigen::Matrix2d::Identity();
    const double condition = invert_with_condition<2>(moment, l);
    const bool degenerate = !(condition <= parameters.max_condition);
    if (!parameters.correct || degenerate) l.setIdentity();
    fallbacks += (parameters.correct && degenerate) ? 1 : 0;
    correction_[i] = l;
    condition_[i] = condition;
    fallback_[i] = (parameters.correct && degenerate) ? 1 : 0;
  }
  fallback_count_ = fallbacks;
}

void CorrectedGradient::apply(std::span<const double> phi, std::span<double> dphi_dxi,
                              std::span<double> dphi_dzeta) const {
  if (nl_ == nullptr) throw std::logic_error("CorrectedGradient::apply before compute");
  apply_stencils<2>(*nl_, [this](std::size_t i, std::size_t k) { return weight_ij(i, k); }, phi,
                    {dphi_dxi, dphi_dzeta});
}

}  // namespace bfsph::operators
