// The free surface along the channel at one snapshot: the vol depth of gauges.hpp at every station
// x_k = x_min + k dx (k = 1 .. M − 1, the lattice's column boundaries), and the level h(x_k) +
// depth above the datum y = 0. One pass over the particles (their volumes binned by column of
// width dx; a station's strip [x_k − dx, x_k + dx) is the two columns beside it), so a profile of
// M stations costs O(N + M), not M gauges' O(N M).
#pragma once

#include <span>
#include <vector>

namespace bfsph::post {

struct SurfaceProfile {
  std::vector<double> x, depth;
};

SurfaceProfile surface_profile(std::span<const double> x, std::span<const double> volume,
                               double x_min, double x_max, double dx);

}  // namespace bfsph::post
