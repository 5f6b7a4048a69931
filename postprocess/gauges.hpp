// Measurements taken on one snapshot's fluid particles: the water depth at a gauge and the surge
// front.
//
// Two gauge depths, the same two a peer code is scored with, so that both codes' numbers compare
// directly. Both work in the physical plane (x = ξ, y = ζ + h(ξ)):
//   vol — the water area in the strip x_g − dx ≤ x < x_g + dx over the strip's width 2 dx, the
//         area being the sum of the particles' volumes there (volumes are the same in the
//         physical and the computational plane). The primary depth (gauges.csv <name>_depth_m):
//         a splash particle adds its own small volume instead of moving the surface, and a
//         column fitted to the surface (volumes dx·L/N) reads its depth L exactly. Half-open, so
//         a lattice always puts exactly two columns in the strip.
//   top — the highest particle with |x − x_g| < dx, plus dx/2, minus the bed at the gauge; 0
//         when there is none. What a surface probe above the water would see, splashes included.
// Over a sloping bed neither is exact for still water: vol averages the two columns' depths
// (off by |h′| times the columns' mean offset from x_g, at most |h′|·dx/2), top reads the highest
// column's surface (off by up to |h′|·dx).
#pragma once

#include <span>

namespace bfsph::post {

double gauge_depth_vol(std::span<const double> x, std::span<const double> volume, double x_gauge,
                       double dx);

double gauge_depth_top(std::span<const double> x, std::span<const double> y, double x_gauge,
                       double dx, double bed_at_gauge);

// The surge front of a flow spreading to +x: the largest x of the fluid particles within 2 dx of
// the bed, plus dx/2 (the particle's cell reaches that far). The walk along those particles' x
// (ascending, from the column's foot) stops at the first gap larger than 2 dx, so a stray
// particle ahead of the front does not count. NaN when no particle is that low.
double front_position(std::span<const double> x, std::span<const double> zeta, double dx);

}  // namespace bfsph::post
