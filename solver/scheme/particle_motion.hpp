// dξ/dt = u, dζ/dt = v − h′(ξ) u (docs/method.md), plus the shift; no particle crosses ζ = 0 or a
// side wall: one that would is put back a tenth of dx inside and loses its velocity into the wall.
// Side walls act at every height (their particles stop at the domain height, the clamp does not).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "scheme/scheme_context.hpp"

namespace bfsph::solver {

struct MotionResult {
  std::size_t wall_corrections = 0;
  std::int64_t escaped = -1;  // index of a particle that left the domain (blow-up), or -1
  std::string escape_cause;
};

MotionResult move_particles(std::span<const std::int32_t> kind, std::span<const double> dh,
                            std::span<const double> d_xi, std::span<const double> d_zeta,
                            const Constants& c, double dt, std::span<double> xi,
                            std::span<double> zeta, std::span<double> u, std::span<double> v);

}  // namespace bfsph::solver
