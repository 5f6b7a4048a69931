// uⁿ⁺¹ = u* − (Δt/ρ) J ∇̂qⁿ⁺¹, q = p + ρ g y (the projection's corrector, Fujioka et al. eq. (9);
// ∇(ρ g y) = ρ g ŷ exactly, so gravity costs no discretisation error).
#pragma once

#include <cstdint>
#include <span>

#include "operators/transformed_operators.hpp"

namespace bfsph::solver {

// ∇q = ∇̂-stencil of q wherever the gradient is exact for linear fields. Where it fell back to
// the uncorrected kernel gradient (a splash, an isolated particle) that would lose ∇(ρ g y) —
// a lone droplet would float — so there ∇q = ∇(q − ρ g y) + ρ g ŷ, gravity exact.
// p: q − ρ g y per particle; scratch_*: of the particle count. Only fluid particles are updated.
// limit_extrema: a particle whose q lies above every fluid neighbour's (or below) takes its
// gradient about the nearest of those bounds instead of its own value — see extremum_centre.
struct CorrectorInputs {
  std::span<const std::int32_t> kind;
  std::span<const std::uint8_t> gradient_fallback;
  std::span<const std::int32_t> free_surface;
  std::span<const double> q, p, u_star, v_star;
  double rho = 1000, g = 9.81, dt = 0;
  bool limit_extrema = true;
};

// q̂_i = clamp(q_i, min_j q_j, max_j q_j) over the fluid neighbours j of a fluid particle i with a
// PPE row (q_i at surface particles, whose Dirichlet values are not spikes but where a linear q
// peaks at the edge, and where i has no fluid neighbour),
// the MPS remedy (Koshizuka & Oka 1996 use p̂_i = min_j p_j) in its mildest form. A lone PPE
// unknown among Dirichlet particles in a thin bore layer took up their compression as a spike,
// and the one-sided gradient of its own spike pushed it further into them, every step (CADAM,
// dx = 0.04, t ≈ 2 s: 4.8 → 6.6 m/s and 65 Pa → 18.6 kPa in 12 steps). About q̂ a particle's excess
// over all its neighbours pushes them away but not itself into them. In smooth fields q̂_i ≠ q_i
// only at a stationary point, where it changes the gradient at second order; q ≡ const (still
// water) is untouched. Walls are left out of the bounds: their q is extrapolated from the spike.
void extremum_centre(const operators::NeighbourList& nl, std::span<const std::int32_t> kind,
                     std::span<const std::int32_t> free_surface, std::span<const double> q,
                     std::span<double> centre);
void correct_velocity(const operators::TransformedOperators& ops, const CorrectorInputs& in,
                      std::span<double> dqdx, std::span<double> dqdy, std::span<double> dpdx,
                      std::span<double> dpdy, std::span<double> u, std::span<double> v);

}  // namespace bfsph::solver
