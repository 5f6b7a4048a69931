// ⟨∇φ⟩_i = Σ_j V_j φ_ij L_i ∇w_ij,  L_i = [Σ_j V_j ∇w_ij ⊗ r_ij]⁻¹ (exact for linear fields).
// Fujioka, Tsuji, Mitsume & Asai, bottom-fitted SPH(2), eqs. (10)–(11); Bonet & Lok, CMAME 1999.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "operators/neighbour_list.hpp"

namespace bfsph::operators {

struct CorrectedGradientParameters {
  // false: L_i = I everywhere, i.e. the standard (uncorrected) SPH gradient — the baseline.
  bool correct = true;
  // Fallback threshold on κ₁(L_i⁻¹). Measured with Wendland C2, h = 1.5 dx: a regular lattice
  // gives 1 inside, 1.5 on a free-surface edge, 1.9 at a corner; ±25 % jitter at most 2.5 (±40 %:
  // 3.1); a jittered single row of particles 7–750, three nearly collinear particles ~10³, a lone
  // pair or an isolated particle ∞. Above the threshold L_i = I, the uncorrected kernel gradient
  // (the kernel is normalised, so no extra scaling): lower order but bounded, where inverting a
  // near-singular moment matrix would amplify noise by κ₁.
  double max_condition = 1.0e2;
};

// The corrected-gradient stencil. The weights g_ij = V_j ∇̃w_ij (∇̃w_ij = L_i ∇w_ij) are the
// single code path: apply() evaluates Σ_j g_ij φ_ij with them, and every operator built on the
// gradient reads them through weight_ij. They are evaluated from L_i, V_j and the stored ∇w_ij
// when read rather than stored (16 bytes per pair): the same arithmetic, the same values.
class CorrectedGradient {
 public:
  // volume: V_j per particle (same indexing as the positions the list was built from). Keeps a
  // pointer to nl: the list must outlive this object and not be rebuilt without recomputing.
  void compute(const NeighbourList& nl, std::span<const double> volume,
               const CorrectedGradientParameters& parameters = {});

  const NeighbourList& neighbour_list() const { return *nl_; }
  // g_ij of particle i's neighbour entry k (nl.begin(i) <= k < nl.end(i)).
  std::array<double, 2> weight_ij(std::size_t i, std::size_t k) const {
    const double v = volume_[static_cast<std::size_t>(nl_->neighbours()[k])];
    const Eigen::Matrix2d& l = correction_[i];
    const double dw_xi = nl_->dw_xi_ij()[k], dw_zeta = nl_->dw_zeta_ij()[k];
    return {v * (l(0, 0) * dw_xi + l(0, 1) * dw_zeta), v * (l(1, 0) * dw_xi + l(1, 1) * dw_zeta)};
  }
  std::span<const double> volume() const { return volume_; }                   // V_j (a copy)
  std::span<const Eigen::Matrix2d> correction() const { return correction_; }  // L_i
  std::span<const double> condition() const { return condition_; }             // κ₁(L_i⁻¹)
  std::span<const std::uint8_t> fallback() const { return fallback_; }  // 1: L_i = I was used
  std::size_t fallback_count() const { return fallback_count_; }

  // (⟨φ_ξ⟩, ⟨φ_ζ⟩)_i.
  void apply(std::span<const double> phi, std::span<double> dphi_dxi,
             std::span<double> dphi_dzeta) const;

 private:
  const NeighbourList* nl_ = nullptr;
  std::vector<double> volume_, condition_;
  std::vector<Eigen::Matrix2d> correction_;
  std::vector<std::uint8_t> fallback_;
  std::size_t fallback_count_ = 0;
};

}  // namespace bfsph::operators
