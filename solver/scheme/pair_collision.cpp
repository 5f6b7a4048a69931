#include "scheme/pair_collision.hpp"

#include <cmath>

namespace bfsph::solver {

std::size_t pair_collision(const operators::NeighbourList& nl, const CollisionInputs& in,
                           std::span<double> du, std::span<double> dv, std::span<double> u,
                           std::span<double> v) {
  const auto n = nl.particle_count();
  const auto nb = nl.neighbours();
  const double d2 = in.distance * in.distance;
  std::size_t collisions = 0;
#pragma omp parallel for schedule(static) reduction(+ : collisions)
  for (std::size_t i = 0; i < n; ++i) {
    du[i] = dv[i] = 0;
    if (in.kind[i] != 0) continue;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
      const auto j = static_cast<std::size_t>(nb[k]);
      if (j == i || in.kind[j] != 0) continue;
      const double rx = nl.xi_ij(i, k), ry = in.y[j] - in.y[i];
      const double r2 = rx * rx + ry * ry;
      // A coincident pair has no normal to collide along; shifting separates it.
      if (r2 >= d2 || r2 == 0) continue;
      const double r = std::sqrt(r2), nx = rx / r, ny = ry / r;
      const double w = (u[j] - u[i]) * nx + (v[j] - v[i]) * ny;
      if (w >= 0) continue;
      const double share = (1 + in.restitution) * in.volume[j] / (in.volume[i] + in.volume[j]);
      du[i] += share * w * nx;
      dv[i] += share * w * ny;
      if (j > i) ++collisions;
    }
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    u[i] += du[i];
    v[i] += dv[i];
  }
  return collisions;
}

}  // namespace bfsph::solver
