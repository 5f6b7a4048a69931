// Δu_i = (1 + e) m_j/(m_i + m_j) min(0, (u_j − u_i)·n_ij) n_ij for fluid pairs closer than d_c;
// the inelastic collision model of MPS (Koshizuka et al. 1998; Lee et al. 2011, J. Comput. Phys.).
#pragma once

#include <cstdint>
#include <span>

#include "operators/neighbour_list.hpp"

namespace bfsph::solver {

// The blow-ups of the long runs (CADAM's bore, the seed case's thin layers) start at fluid pairs
// that have closed to a fraction of dx: their kernel gradients and SPH(2) weights become large,
// and the PPE answers with a pressure difference that throws one of them out in a single step.
// Shifting cannot stop a pair that closes within one or two steps. The collision removes the
// approaching part of such a pair's relative velocity (restitution e: 0 perfectly inelastic,
// 1 elastic) before it moves, conserving momentum and never adding kinetic energy. Pairs are
// treated together (Jacobi: every change uses the velocities from before the collisions), so the
// result is independent of thread count and particle order. Returns how many pairs collided.
struct CollisionInputs {
  std::span<const std::int32_t> kind;
  std::span<const double> y;       // physical height ζ + h(ξ): pairs meet in the physical plane
  std::span<const double> volume;  // mass ratio: the particles share one density
  double distance = 0;             // d_c [m]
  double restitution = 0.2;
};

std::size_t pair_collision(const operators::NeighbourList& nl, const CollisionInputs& in,
                           std::span<double> du, std::span<double> dv, std::span<double> u,
                           std::span<double> v);

}  // namespace bfsph::solver
