// ∇·r_i = Σ_j V_j r_ij·∇w_ij (2 inside, less near the surface); n_i = −∇C_i/|∇C_i| physical.
// Free-surface detection as in Lee et al., JCP 227 (2008) 8417; Dirichlet value p = ρ g d from the
// particle's depth below the surface (p = 0 at the surface, not at the particle;
// docs/method.md).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "operators/neighbour_list.hpp"

namespace bfsph::solver {

struct FreeSurface {
  std::vector<double> position_divergence;     // Σ_j V_j r_ij·∇w_ij
  std::vector<double> normal_x, normal_y;      // outward unit normal, physical plane
  std::vector<double> normal_xi, normal_zeta;  // outward unit normal, computational plane
  std::vector<std::int32_t> flag;              // 1: fluid particle on the free surface
  std::vector<std::int32_t> candidate;         // 1: below the threshold, before confirmation
  std::vector<double> depth;                   // distance below the reconstructed surface
  std::size_t count = 0;
};

// Fluid particles only (fixed particles never are): a candidate where ∇·r < threshold or where
// the neighbourhood is one-sided, |∇C| h > gradient_threshold (0: off), confirmed by an empty scan
// region along its normal or an empty sector of its support wider than open_sector_degrees (0:
// off), unless ∇·r < certain_threshold. The volume is the
// colour volume (side-wall particles above the water count as air). With a non-empty `density`
// (number density C_i), the measure is 2 C_i / c0 instead of ∇·r, on the same scale.
void detect_free_surface(const operators::NeighbourList& nl, std::span<const double> volume,
                         std::span<const std::int32_t> kind, std::span<const double> dh,
                         double threshold, double certain_threshold, double gradient_threshold,
                         double open_sector_degrees, std::span<const double> density, double c0,
                         FreeSurface& out);

// A closed domain (free_surface.detection = "none"): every array sized for n particles, no flag,
// no normal — so the PPE has no Dirichlet row and shifting acts in full everywhere.
void no_free_surface(std::size_t n, FreeSurface& out);

// Each surface particle's depth below the surface: half its cell (dx wide, V/dx high) along the
// outward normal. Seeded columns end exactly on the water surface, so still water starts exactly
// hydrostatic; and the value belongs to the particle alone — a Dirichlet value that fell as a
// particle rose (e.g. a distance to a surface fitted through its neighbours) would feed back into
// an instability, where this one is as neutral as p = 0 on a flat bed (over a slope it is not:
// docs/decisions.md).
void surface_depth(std::span<const double> volume, double dx, FreeSurface& fs);

// The Dirichlet value of q = p + ρ g y at a surface particle is for the end of the step (the
// pressure the projection solves for is pⁿ⁺¹), so it takes the height the particle will have
// then, y + Δt v*, not its height now. Taken at yⁿ, the surface condition lags the motion by a
// step, and grid-scale surface waves over a sloping bed grow from round-off (still water over
// the bump: 1.5 /s at Δt = 0.01 s, docs/decisions.md). Taken here it damps them at O(Δt); a
// slower growth of spatial origin is still there underneath at small Δt (the same record).
void advance_surface_level(std::span<const std::int32_t> free_surface, std::span<const double> v,
                           double rho_g, double dt, std::span<double> surface_q);

}  // namespace bfsph::solver
