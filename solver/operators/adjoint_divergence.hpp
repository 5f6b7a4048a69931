// D̃_i u = u_i·Σ_j a_ij + Σ_j V_j u_j·J_j L_j ∇w_ij = −(Gᵀu)_i in ⟨f, g⟩ = Σ_i V_i f_i g_i,
// with G the transformed corrected gradient (Bonet & Lok, CMAME 1999; Cummins & Rudman, JCP 1999).
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <span>

#include "operators/transformed_operators.hpp"

namespace bfsph::operators {

// The divergence whose negative adjoint is the corrector's gradient: with it in the PPE source,
// the projection u = u* − (Δt/ρ) G q changes the kinetic energy by (Δt²/ρ)(⟨q, ∇²q⟩ + ½|Gq|²),
// which is ≤ 0 whenever the PPE Laplacian is at least half as strong as DG — on smooth fields
// (∇² ≈ DG) and on particle-scale noise (DG ≈ 0) alike. Only fluid particles (kind 0) carry a
// corrected velocity, so only their u enters; walls enter through u_i·Σ_j a_ij (a flux into
// a wall reads as compression). The price: where the support is cut (the free surface) Σ_j a_ij
// ≠ 0 and a uniform translation reads as divergence, which the projection then brakes.
// correction: L_j per particle; dh: h′ at each particle.
void adjoint_divergence(const TransformedOperators& ops,
                        std::span<const Eigen::Matrix2d> correction, std::span<const double> dh,
                        std::span<const double> volume, std::span<const std::int32_t> kind,
                        std::span<const double> u, std::span<const double> v,
                        std::span<double> div);

}  // namespace bfsph::operators
