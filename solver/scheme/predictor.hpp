// u* = uⁿ + Δt ν ∇²uⁿ, with ∇² = c·D̂ the transformed SPH(2) Laplacian; gravity enters through
// the piezometric pressure q = p + ρ g y. Stabilized ISPH (Asai et al. 2012), Fujioka et al. eq.
// (9).
#pragma once

#include <cstdint>
#include <span>

#include "operators/transformed_operators.hpp"

namespace bfsph::solver {

struct PredictorInputs {
  std::span<const std::int32_t> kind;
  std::span<const double> u, v;
  double nu = 0, dt = 0;
};

// Fluid particles get u*; fixed particles get the wall's own velocity (zero: with q = p + ρgy the
// wall's Δt g is already absorbed); the time loop then mirrors the fluid's u* onto them
// for the divergence (free or no slip), which keeps still water exact.
// lap_u, lap_v: scratch of the particle count (untouched when ν = 0).
// Explicit diffusion is stable on a row only while Δt ν |d_i| ≤ 1, d_i = −(∇²)_ii = Σ_j a_ij;
// the global Δt holds that for rows like the lattice's (d_i ~ 6/dx²), but a splash particle whose
// SPH(2) moment matrix is nearly singular can have |d_i| orders of magnitude larger (one step of
// the viscous term turned a seed-case run's energy from +5 % to +27 %). Such a row takes the step
// θ_i Δt, θ_i = 1/(Δt ν d_i), which makes u*_i a weighted mean of its neighbours, or no viscous
// step if it is non-elliptic (d_i < 0, an anti-diffusion; near a free surface SPH(2) rows often
// are, harmlessly while Δt ν |d_i| is small). Returns the number of rows limited.
std::size_t predict_velocity(const operators::TransformedOperators& ops, const PredictorInputs& in,
                             std::span<double> lap_u, std::span<double> lap_v,
                             std::span<double> u_star, std::span<double> v_star);

}  // namespace bfsph::solver
