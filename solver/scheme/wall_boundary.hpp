// q_w = Σ_f w_wf q_f,  w_wf = W_wf / Σ_f W_wf (fluid neighbours f of w), q = p + ρ g y: the
// generalised wall condition p_w = Σ_f w_wf (p_f + ρ g (y_f − y_w)) of Adami, Hu & Adams, JCP 231
// (2012) 7057, written for the piezometric pressure the solver works with.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "operators/neighbour_list.hpp"
#include "scheme/scheme_context.hpp"

namespace bfsph::solver {

// Which wall a fixed particle belongs to (computed once: fixed particles never move). Above
// `lid_zeta` (a closed domain) a particle belongs to the lid, or to an upper corner beyond a side
// wall; the default (+inf) is an open top.
std::vector<WallSide> classify_walls(std::span<const double> xi, std::span<const double> zeta,
                                     std::span<const std::int32_t> kind, double x_min, double x_max,
                                     double lid_zeta = std::numeric_limits<double>::infinity());

// Per pair: the Shepard weight w_wf = W_wf / Σ_f W_wf of each fluid neighbour f of a fixed
// particle w (0 elsewhere); per fixed particle whether it has any fluid neighbour (if not, it is
// outside every fluid particle's support: its q row is simply q = 0, its velocity 0). Computed
// once per step; the pressure rows and the wall velocities both extrapolate with it. Only the
// rows of fixed particles with fluid neighbours are stored (6–16 % of the pairs in the cases
// here), so the weights cost 8 bytes per such pair, not per pair of the whole list.
struct WallExtrapolation {
  // w_wf of particle i's neighbour entry k (nl.begin(i) <= k < nl.end(i)).
  double weight_ij(std::size_t i, std::size_t k) const {
    return has_fluid[i] ? weight[static_cast<std::size_t>(static_cast<std::int64_t>(k) + shift[i])]
                        : 0.0;
  }

  std::vector<std::uint8_t> has_fluid;
  std::vector<double> kernel_sum;   // Σ_f W_wf per fixed particle (0 for fluid ones)
  std::vector<double> weight;       // the stored rows, one after another
  std::vector<std::int64_t> shift;  // weight[k + shift[i]] is entry k of row i (stored rows)
};
void wall_extrapolation(const operators::NeighbourList& nl, std::span<const std::int32_t> kind,
                        WallExtrapolation& out);

// q_w = Σ_j w_wj q_j at every fixed particle with fluid neighbours (the PPE's wall rows, ∂q/∂n =
// 0), for when the fluid values changed after the solve: clipping a fluid pressure while its walls
// kept the solve's values gave a wall–fluid jump of 7.7e7 Pa and a 521 m/s kick (CADAM bore, dx =
// 0.04).
void extrapolate_to_walls(const operators::NeighbourList& nl, std::span<const std::int32_t> kind,
                          const WallExtrapolation& weights, std::span<double> q);

// Shepard-weighted fluid velocity at each fixed particle, mirrored so the wall velocity is zero:
// free slip reverses the normal component (physical bed normal, or ±x at side walls), no slip
// reverses both. Used by the viscous term and, on u*, by the divergence in the PPE source.
// A no-slip lid moving at U along its tangent t mirrors about U t instead: u_w = 2U t − ū, so
// the velocity halfway between fluid and wall is the lid's; a free-slip lid acts like the bed.
void wall_velocity(const operators::NeighbourList& nl, const WallExtrapolation& weights,
                   std::span<const WallSide> side, std::span<const double> dh, bool no_slip,
                   std::span<double> u, std::span<double> v, double lid_velocity = 0);

// The volume each particle contributes to the colour function (free-surface detection, normals,
// number density, shifting): a side-wall particle above the water next to its wall stands for
// air, not fluid, so it counts 0 — else a surface particle in the corner would look interior.
// Fluid, bed and corner particles count fully; a side-wall particle counts when fluid within
// 1.5 dx of that wall occupies its row.
void colour_volume(std::span<const std::int32_t> kind, std::span<const WallSide> side,
                   std::span<const double> xi, std::span<const double> zeta, double x_min,
                   double x_max, double dx, std::span<const double> volume,
                   std::vector<std::uint8_t>& rows_left, std::vector<std::uint8_t>& rows_right,
                   std::span<double> out);

}  // namespace bfsph::solver
