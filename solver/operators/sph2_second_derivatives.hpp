// [⟨φ_ξξ⟩ ⟨φ_ζζ⟩ 2⟨φ_ξζ⟩]_i = 2 M_i⁻¹ Σ_j V_j F_ij q_ij (φ_ij − r_ij·⟨∇φ⟩_i), M_i = Σ V F q pᵀ.
// SPH(2): Fujioka, Tsuji, Mitsume & Asai, eqs. (12)–(17); V_k, not the printed V_j, inside A(a,b).
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "operators/corrected_gradient.hpp"

namespace bfsph::operators {

struct Sph2Parameters {
  // Fallback threshold on κ₁(M_i) (M_i is dimensionless). Measured with Wendland C2, h = 1.5 dx:
  // a regular lattice gives 4.5 inside and 17 on free-surface edges and corners; ±25 % jitter
  // median 5, at most 7·10² (corners); ±40 % at most 3.3·10³. Neighbourhoods that cannot see
  // curvature in some direction give far more: a jittered two-row film up to 1.5·10⁵ (a regular
  // one 10¹⁶), a 2 × 2 blob 2·10³–8·10⁴, a line of particles 10¹⁹, a lone pair or an isolated
  // particle ∞. Above the threshold the particle falls back to the Morris Laplacian split
  // isotropically: φ_ξξ = φ_ζζ = ½ ⟨∇²φ⟩_Morris, φ_ξζ = 0, and the second-order gradient becomes
  // the corrected gradient. This is low order (and inexact wherever h′ ≠ 0, since the transformed
  // Laplacian weights φ_ξξ and φ_ζζ differently) but bounded and diffusive, which is what an
  // almost isolated splash particle needs. A gradient fallback at the same particle makes SPH(2)
  // inexact too (eq. 12 assumes the gradient is exact for linear fields) but not unstable.
  double max_condition = 1.0e4;
};

// The SPH(2) stencil: per pair, weights s_ij with ⟨φ_ab⟩_i = Σ_j s^{ab}_ij φ_ij. Substituting the
// corrected-gradient stencil ⟨∇φ⟩_i = Σ_k g_ik φ_ik into eq. (12) gives
//   s_ik = 2 M_i⁻¹ (V_k F_ik q_ik − B_i g_ik),  B_i = Σ_j V_j F_ij q_ij r_ijᵀ,
// on the same neighbour pattern. With C_i = Σ_k q_ik g_ikᵀ, eq. (13) is M_i = Q_i − B_i C_iᵀ,
// Q_i = Σ_j V_j F_ij q_ij q_ijᵀ: one pass for the moments, one for the weights.
//
// By-product: for a quadratic φ the corrected gradient errs by exactly ½ C_iᵀ d_i (d the vector
// on the left of eq. 12), so ∇φ_i = ⟨∇φ⟩_i − ½ C_iᵀ d_i is exact for quadratics on any
// non-degenerate particle set ("second-order gradient", weights g_ik − ½ C_iᵀ s_ik). The paper
// uses the corrected gradient; this one is offered for the transformed operators.
//
// Only the per-particle moments (M_i⁻¹, B_i, C_i) are stored; a pair's weights are evaluated
// from them when read. Every consumer reads them once per step (the solver only to combine the
// transformed Laplacian), so storing five arrays per pair (40 bytes) bought nothing but memory
// traffic. The evaluation repeats the same arithmetic, so the weights are the same to the bit.
struct Sph2PairWeights {
  double xixi, zetazeta, xizeta;        // s^ξξ_ik, s^ζζ_ik and the weight of φ_ξζ itself
  double gradient2_xi, gradient2_zeta;  // the second-order gradient's g_ik − ½ C_iᵀ s_ik
};

class Sph2SecondDerivatives {
 public:
  // Uses gradient's neighbour list, weights and volumes V_j, which are referenced (not copied):
  // both must outlive this object and stay unchanged while it is read (Sph2Geometry keeps them
  // together).
  void compute(const CorrectedGradient& gradient, const Sph2Parameters& parameters = {});
  // Points at another copy of the same corrected gradient (used when a geometry is copied).
  void rebind(const CorrectedGradient& gradient) { gradient_ = &gradient; }

  const NeighbourList& neighbour_list() const { return *nl_; }
  // The weights of particle i's neighbour entry k (nl.begin(i) <= k < nl.end(i)).
  Sph2PairWeights weights_ij(std::size_t i, std::size_t k) const;
  std::span<const Eigen::Matrix3d> inverse_moment() const { return inverse_moment_; }  // M_i⁻¹
  std::span<const double> condition() const { return condition_; }                     // κ₁(M_i)
  std::span<const std::uint8_t> fallback() const { return fallback_; }  // 1: Morris split used
  std::size_t fallback_count() const { return fallback_count_; }

  void apply(std::span<const double> phi, std::span<double> phi_xixi,
             std::span<double> phi_zetazeta, std::span<double> phi_xizeta) const;
  // The second-order gradient (see above).
  void apply_gradient2(std::span<const double> phi, std::span<double> dphi_dxi,
                       std::span<double> dphi_dzeta) const;

 private:
  const NeighbourList* nl_ = nullptr;
  const CorrectedGradient* gradient_ = nullptr;
  std::vector<double> condition_;
  std::vector<Eigen::Matrix3d> inverse_moment_;
  std::vector<Eigen::Matrix<double, 3, 2>> b_, c_;  // B_i, C_i
  std::vector<std::uint8_t> fallback_;
  std::size_t fallback_count_ = 0;
};

}  // namespace bfsph::operators
