// Particles on a uniform square lattice in the computational plane (ξ, ζ): fluid wherever the
// physical point (ξ, ζ + h(ξ)) is water, plus fixed wall and dummy layers below ζ = 0 and beyond
// the side walls, and above ζ = height when the domain has a lid. The Jacobian of the map is 1, so
// volumes never change: dx² on the lattice, and dx·L/N where a column's water interval of length L
// is fitted with N = round(L/dx) particles.
#pragma once

#include "bfsph/bottom_spline.hpp"
#include "bfsph/particles.hpp"
#include "water_regions.hpp"

namespace bfsph {

struct Lattice {
  double x_min = 0, x_max = 0, dx = 0;
  int layers = 3;           // wall (first) + dummy layers
  double height = 0;        // ζ of the top of the side walls; 0 = twice the deepest water
  bool fit_surface = true;  // stretch each column's water interval to a whole number of cells
  bool lid = false;         // wall + dummy layers above ζ = height too (a closed box)
};

struct SeedResult {
  Particles particles;
  double height = 0;        // resolved side-wall height
  double max_depth = 0;     // deepest initial water column above the bed
  double water_top = 0;     // highest water surface above the bed (ζ), before a lid clips it
  double water_top_xi = 0;  // where it is
};

SeedResult seed_particles(const WaterRegions& water, const CubicSpline& bed,
                          const Lattice& lattice);

}  // namespace bfsph
