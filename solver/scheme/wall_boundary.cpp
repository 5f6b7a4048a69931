#include "scheme/wall_boundary.hpp"

#include <algorithm>
#include <cmath>

#include "operators/rewritten_buffer.hpp"

namespace bfsph::solver {

std::vector<WallSide> classify_walls(std::span<const double> xi, std::span<const double> zeta,
                                     std::span<const std::int32_t> kind, double x_min, double x_max,
                                     double lid_zeta) {
  std::vector<WallSide> side(xi.size(), WallSide::none);
  for (std::size_t i = 0; i < xi.size(); ++i) {
    if (kind[i] == 0) continue;
    const bool inside = xi[i] >= x_min && xi[i] <= x_max;
    if (zeta[i] < 0)
      side[i] = inside ? WallSide::bed : WallSide::corner;
    else if (zeta[i] > lid_zeta)
      side[i] = inside ? WallSide::lid : WallSide::corner;
    else
      side[i] = xi[i] < x_min ? WallSide::left : WallSide::right;
  }
  return side;
}

void wall_extrapolation(const operators::NeighbourList& nl, std::span<const std::int32_t> kind,
                        WallExtrapolation& out) {
  const auto n = nl.particle_count();
  out.has_fluid.assign(n, 0);
  out.kernel_sum.assign(n, 0.0);
  out.shift.resize(n);
  const auto nb = nl.neighbours();
  const auto& kernel = nl.kernel();
  // Which rows are stored (and their normalisers), then where each starts, then their weights.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] == 0) continue;
    double wsum = 0;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k)
      if (kind[static_cast<std::size_t>(nb[k])] == 0) wsum += kernel.value(nl.distance_ij(i, k));
    out.kernel_sum[i] = wsum;
    out.has_fluid[i] = wsum <= 0 ? 0 : 1;
  }
  std::int64_t stored = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!out.has_fluid[i]) continue;
    out.shift[i] = stored - static_cast<std::int64_t>(nl.begin(i));
    stored += static_cast<std::int64_t>(nl.end(i) - nl.begin(i));
  }
  operators::resize_for_overwrite(out.weight, static_cast<std::size_t>(stored));
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!out.has_fluid[i]) continue;
    const double wsum = out.kernel_sum[i];
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k)
      out.weight[static_cast<std::size_t>(static_cast<std::int64_t>(k) + out.shift[i])] =
          kind[static_cast<std::size_t>(nb[k])] == 0 ? kernel.value(nl.distance_ij(i, k)) / wsum
                                                     : 0.0;
  }
}

void extrapolate_to_walls(const operators::NeighbourList& nl, std::span<const std::int32_t> kind,
                          const WallExtrapolation& weights, std::span<double> q) {
  const auto n = nl.particle_count();
  const auto nb = nl.neighbours();
  // Fixed particles read only fluid values, so updating them in place is order-independent.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] == 0 || !weights.has_fluid[i]) continue;
    double sum = 0;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) sum += weights.weight_ij(i, k) * q[nb[k]];
    q[i] = sum;
  }
}

void wall_velocity(const operators::NeighbourList& nl, const WallExtrapolation& weights,
                   std::span<const WallSide> side, std::span<const double> dh, bool no_slip,
                   std::span<double> u, std::span<double> v, double lid_velocity) {
  const auto n = nl.particle_count();
  const auto nb = nl.neighbours();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (side[i] == WallSide::none) continue;
    if (!weights.has_fluid[i]) {
      u[i] = v[i] = 0;
      continue;
    }
    double us = 0, vs = 0;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
      const auto j = static_cast<std::size_t>(nb[k]);
      us += weights.weight_ij(i, k) * u[j];
      vs += weights.weight_ij(i, k) * v[j];
    }
    if (side[i] == WallSide::lid && no_slip) {
      // The lid lies at ζ = height, parallel to the bed: it moves at U along the bed tangent
      // t = (1, h′)/√(1+h′²). Corners beyond it stay at rest (below), as the lid's ends do in
      // Ghia et al.'s cavity.
      const double s = lid_velocity / std::sqrt(1 + dh[i] * dh[i]);
      u[i] = 2 * s - us;
      v[i] = 2 * s * dh[i] - vs;
      continue;
    }
    if (no_slip || side[i] == WallSide::corner) {
      u[i] = -us;
      v[i] = -vs;
      continue;
    }
    double nx = 1, ny = 0;
    if (side[i] == WallSide::bed || side[i] == WallSide::lid) {
      const double s = 1 / std::sqrt(1 + dh[i] * dh[i]);
      nx = -dh[i] * s;
      ny = s;
    }
    const double un = us * nx + vs * ny;
    u[i] = us - 2 * un * nx;
    v[i] = vs - 2 * un * ny;
  }
}

void colour_volume(std::span<const std::int32_t> kind, std::span<const WallSide> side,
                   std::span<const double> xi, std::span<const double> zeta, double x_min,
                   double x_max, double dx, std::span<const double> volume,
                   std::vector<std::uint8_t>& rows_left, std::vector<std::uint8_t>& rows_right,
                   std::span<double> out) {
  std::fill(rows_left.begin(), rows_left.end(), 0);
  std::fill(rows_right.begin(), rows_right.end(), 0);
  auto mark = [&](std::vector<std::uint8_t>& rows, double z) {
    const auto row = static_cast<std::ptrdiff_t>(std::floor(z / dx));
    if (row < 0) return;
    if (static_cast<std::size_t>(row) >= rows.size()) rows.resize(row + 1, 0);
    rows[static_cast<std::size_t>(row)] = 1;
  };
  for (std::size_t i = 0; i < kind.size(); ++i) {
    if (kind[i] != 0) continue;
    if (xi[i] < x_min + 1.5 * dx) mark(rows_left, zeta[i]);
    if (xi[i] > x_max - 1.5 * dx) mark(rows_right, zeta[i]);
  }
  for (std::size_t i = 0; i < kind.size(); ++i) {
    out[i] = volume[i];
    if (side[i] != WallSide::left && side[i] != WallSide::right) continue;
    const auto& rows = side[i] == WallSide::left ? rows_left : rows_right;
    const auto row = static_cast<std::size_t>(std::max(0.0, std::floor(zeta[i] / dx)));
    if (row >= rows.size() || !rows[row]) out[i] = 0;
  }
}

}  // namespace bfsph::solver
