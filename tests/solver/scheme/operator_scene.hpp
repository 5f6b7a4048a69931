// A SchemeLayout with its neighbour list and SPH(2) geometry built: the scene of the sub-step tests
// that apply the operators (predictor, shifting).
#pragma once

#include <utility>

#include "operators/sph2_geometry.hpp"
#include "scheme_layout.hpp"

namespace bfsph::test {

struct OperatorScene {
  SchemeLayout s;
  operators::NeighbourList nl;
  operators::Sph2Geometry geometry;

  explicit OperatorScene(SchemeLayout layout) : s(std::move(layout)) { rebuild(); }
  // After the positions changed.
  void rebuild() {
    nl.set_kernel(operators::Kernel::from_spacing(s.dx));
    nl.build(s.xi, s.zeta);
    geometry.update(nl, s.volume);
  }
};

}  // namespace bfsph::test
