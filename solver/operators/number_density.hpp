// C_i = Σ_j V_j w_ij (self included), and ρ*_i = ρ0 C_i / C0 with C0 the full-lattice value.
// Summation density in the computational plane (Asai et al., J. Appl. Math. 2012, 139583).
#pragma once

#include <cstdint>
#include <span>

#include "operators/neighbour_list.hpp"

namespace bfsph::operators {

void number_density(const NeighbourList& nl, std::span<const double> volume, std::span<double> c);

// Mean of C_i / C0 − 1 over the fluid particles with no free-surface particle in their support
// (positive = compressed; NaN if there is none): the density drift of the conservation check, the
// same measure the postprocessor reports from the snapshots.
double mean_interior_density_error(const NeighbourList& nl, std::span<const std::int32_t> kind,
                                   std::span<const std::int32_t> free_surface,
                                   std::span<const double> c, double c0);

// C0 of an infinite square lattice of spacing dx with volume dx² per particle.
double lattice_number_density(const Kernel& kernel, double dx);

}  // namespace bfsph::operators
