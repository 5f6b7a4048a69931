// What every sub-step of a time step reads: the particle arrays, the bed at each particle, the
// operators of this step, and the constants of the case. Built once; refreshed each step.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "bfsph/bottom_spline.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/sph2_geometry.hpp"
#include "operators/transformed_operators.hpp"

namespace bfsph::solver {

// Where a fixed particle sits: under the bed, beyond a side wall, in a corner beyond both, or
// above the lid of a closed domain.
enum class WallSide : std::int8_t { none = 0, bed = 1, left = 2, right = 3, corner = 4, lid = 5 };

struct Constants {
  double rho = 1000, nu = 1e-6, g = 9.81, dx = 0;
  double x_min = 0, x_max = 0, height = 0;
  int wall_layers = 3;
  bool no_slip = false;
  bool lid = false;         // closed domain: wall layers above ζ = height
  double lid_velocity = 0;  // tangential velocity of the lid
};

// Per-particle bed data: h′, h″ at ξ and the physical height y = ζ + h(ξ).
struct BedAtParticles {
  std::vector<double> dh, d2h, y;
  void update(const CubicSpline& bed, std::span<const double> xi, std::span<const double> zeta,
              std::span<const std::int32_t> kind, bool fixed_too);
};

}  // namespace bfsph::solver
