// u·n ≥ 0 within dx/2 of the bed for free-surface particles, n = (−h′, 1)/√(1 + h′²); the
// kinematic bed condition the PPE enforces for every other fluid particle (Fujioka et al.;
// docs/method.md, "Pair collisions and bed contact").
#pragma once

#include <cstdint>
#include <span>

namespace bfsph::solver {

// (u, v) less its component along the bed normal n: what is left slides along the bed
// (dζ/dt = v − h′u = 0) and never has more kinetic energy than before, unlike setting v = h′u,
// which gives a particle running horizontally into an upslope a vertical speed for nothing.
inline void remove_bed_normal_velocity(double dh, double& u, double& v) {
  const double s = (v - dh * u) / (1 + dh * dh);
  u += dh * s;
  v -= s;
}

// A surface particle carries a Dirichlet pressure, so no PPE row holds it off the bed: in a thin
// layer it kept whatever velocity it had into the bed and came to rest on the motion clamp, where
// piles of such particles started the CADAM bore's blow-ups. Here the bed-normal velocity of a
// surface particle closer than `contact` (dx/2, its half cell) that moves into the bed is removed
// (an inelastic contact: the tangential velocity stays). Returns how many particles it touched.
std::size_t bed_contact(std::span<const std::int32_t> kind, std::span<const std::int32_t> surface,
                        std::span<const double> zeta, std::span<const double> dh, double contact,
                        std::span<double> u, std::span<double> v);

}  // namespace bfsph::solver
