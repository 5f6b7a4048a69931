// Per step: L_i, g_ij = V_j L_i ∇w_ij and M_i⁻¹ (SPH(2)), computed once, shared by all.
// The precomputation behind Fujioka, Tsuji, Mitsume & Asai eqs. (10)–(17) (docs/method.md).
#include "operators/sph2_geometry.hpp"

namespace bfsph::operators {

void Sph2Geometry::update(const NeighbourList& nl, std::span<const double> volume,
                          const Sph2GeometryParameters& parameters) {
  gradient_.compute(nl, volume, parameters.gradient);
  second_.compute(gradient_, parameters.second_derivatives);
}

}  // namespace bfsph::operators
