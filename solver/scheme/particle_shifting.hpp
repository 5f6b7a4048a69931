// δr_i = −D ∇C_i, D = A h U Δt, tangential only on the free surface, capped; u_i += (δr·∇̂)u_i.
// Particle shifting of Lind, Xu, Stansby & Rogers, JCP 231 (2012) 1499, in the (ξ, ζ) plane.
#pragma once

#include <cstdint>
#include <span>

#include "operators/corrected_gradient.hpp"
#include "scheme/free_surface.hpp"

namespace bfsph::solver {

struct ShiftingInputs {
  std::span<const std::int32_t> kind;
  std::span<const double> volume;
  double coefficient = 2, h = 0, speed = 0, dt = 0, cap = 0;
  bool velocity_correction = true;  // u += δr·∇u (else the velocities are left as they are)
};

// Writes the shift (d_xi, d_zeta) of every fluid particle (0 for fixed ones) and corrects u, v by
// their computational-plane gradients; grad_* are scratch of the particle count.
void particle_shifting(const operators::CorrectedGradient& gradient, const FreeSurface& fs,
                       const ShiftingInputs& in, std::span<double> d_xi, std::span<double> d_zeta,
                       std::span<double> u, std::span<double> v, std::span<double> grad_a,
                       std::span<double> grad_b, std::span<double> grad_c,
                       std::span<double> grad_d);

}  // namespace bfsph::solver
