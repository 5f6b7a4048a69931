// S_i = { j ≠ i : |r_j − r_i| < support }, with ∇w_ij cached per pair and r_ij = r_j − r_i, |r_ij|.
// Cell-linked list (Hockney & Eastwood 1988) in the computational plane (ξ, ζ); docs/method.md.
#include "operators/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "operators/rewritten_buffer.hpp"

namespace bfsph::operators {

template <class T>
void NeighbourList::resize_counted(std::vector<T>& v, std::size_t n) {
  if (resize_for_overwrite(v, n)) ++buffer_growths_;
}

void NeighbourList::build(std::span<const double> xi, std::span<const double> zeta) {
  const std::size_t n = xi.size();
  if (zeta.size() != n)
    throw std::invalid_argument("NeighbourList::build: xi and zeta sizes differ");
  if (n >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::invalid_argument("NeighbourList::build: too many particles for 32-bit indices");
  resize_counted(offsets_, n + 1);
  offsets_[0] = 0;
  resize_counted(xi_, n);
  resize_counted(zeta_, n);
  std::copy(xi.begin(), xi.end(), xi_.begin());
  std::copy(zeta.begin(), zeta.end(), zeta_.begin());
  if (n == 0) return;

  double xi_min = xi[0], xi_max = xi[0], zeta_min = zeta[0], zeta_max = zeta[0];
  bool finite = true;
  for (std::size_t i = 0; i < n; ++i) {
    finite = finite && std::isfinite(xi[i]) && std::isfinite(zeta[i]);
    xi_min = std::min(xi_min, xi[i]);
    xi_max = std::max(xi_max, xi[i]);
    zeta_min = std::min(zeta_min, zeta[i]);
    zeta_max = std::max(zeta_max, zeta[i]);
  }
  if (!finite) throw std::invalid_argument("NeighbourList::build: non-finite particle position");

  const double cutoff = kernel_.support_radius();
  const double cutoff2 = cutoff * cutoff;
  const double span_xi = (xi_max - xi_min) / cutoff, span_zeta = (zeta_max - zeta_min) / cutoff;
  const double max_cells = std::max(64.0 * static_cast<double>(n), double(1 << 22));
  if ((span_xi + 1.0) * (span_zeta + 1.0) > max_cells)
    throw std::runtime_error("NeighbourList::build: particles span " + std::to_string(span_xi) +
                             " x " + std::to_string(span_zeta) +
                             " cells, too many for a dense cell grid (escaped particle?)");
  const std::size_t nx = static_cast<std::size_t>(span_xi) + 1;
  const std::size_t nz = static_cast<std::size_t>(span_zeta) + 1;
  const std::size_t cells = nx * nz;

  // Counting sort by cell.
  resize_counted(cell_of_, n);
  resize_counted(cell_start_, cells + 1);
  resize_counted(cell_particle_, n);
  resize_counted(cell_xi_, n);
  resize_counted(cell_zeta_, n);
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto cx = std::min(nx - 1, static_cast<std::size_t>((xi[i] - xi_min) / cutoff));
    const auto cz = std::min(nz - 1, static_cast<std::size_t>((zeta[i] - zeta_min) / cutoff));
    cell_of_[i] = cx + nx * cz;
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  resize_counted(fill_, cells);  // running fill position per cell
  std::copy(cell_start_.begin(), cell_start_.end() - 1, fill_.begin());
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t slot = fill_[cell_of_[i]]++;
    cell_particle_[slot] = static_cast<std::int32_t>(i);
    cell_xi_[slot] = xi[i];
    cell_zeta_[slot] = zeta[i];
  }

  // Visits the candidates of i (3×3 cells, in cell order) and calls f(slot, dx, dz) for each.
  const auto for_each_candidate = [&](std::size_t i, auto&& f) {
    const std::size_t c = cell_of_[i];
    const std::size_t cx = c % nx, cz = c / nx;
    const double x_i = xi[i], z_i = zeta[i];
    for (std::size_t bz = (cz > 0 ? cz - 1 : 0); bz <= std::min(cz + 1, nz - 1); ++bz) {
      const std::size_t row = bz * nx;
      const std::size_t first = cell_start_[row + (cx > 0 ? cx - 1 : 0)];
      const std::size_t last = cell_start_[row + std::min(cx + 1, nx - 1) + 1];
      for (std::size_t s = first; s < last; ++s) f(s, cell_xi_[s] - x_i, cell_zeta_[s] - z_i);
    }
  };

  // Both passes go without a branch on the support test: in a disordered flow whether a
  // candidate is inside is a coin toss for the branch predictor (CADAM at t = 40 s: the build
  // took 2.7 times as long as on the initial lattice, with the same candidates per particle).
  const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < ni; ++ii) {
    std::size_t k = 0;
    for_each_candidate(static_cast<std::size_t>(ii), [&](std::size_t, double dx, double dz) {
      k += static_cast<std::size_t>(dx * dx + dz * dz < cutoff2);
    });
    offsets_[ii + 1] = k - 1;  // less i itself (r = 0); the prefix sum below makes it an offset
  }
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];

  const std::size_t pairs = offsets_[n];
  resize_counted(neighbours_, pairs);
  resize_counted(dw_xi_ij_, pairs);
  resize_counted(dw_zeta_ij_, pairs);

  const Kernel kernel = kernel_;
  int mismatched = 0;
#pragma omp parallel for schedule(static) reduction(| : mismatched)
  for (std::int64_t ii = 0; ii < ni; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const std::size_t begin = offsets_[i], len = offsets_[i + 1] - begin;
    // Every candidate is written to the row's next free slot, which only a neighbour claims; once
    // the row is full the rest go to a sink (a select, not a branch).
    std::int32_t sink = 0;
    std::size_t k = 0;
    for_each_candidate(i, [&](std::size_t s, double dx, double dz) {
      const std::int32_t j = cell_particle_[s];
      std::int32_t* slot = k < len ? &neighbours_[begin + k] : &sink;
      *slot = j;
      k += static_cast<std::size_t>((dx * dx + dz * dz < cutoff2) &
                                    (j != static_cast<std::int32_t>(i)));
    });
    // Both passes must take the same comparisons (were one contracted into an FMA and not the
    // other, the row's last slots would keep indices of the last build): checked, not assumed.
    mismatched |= static_cast<int>(k != len);
    const double x_i = xi[i], z_i = zeta[i];
    for (std::size_t q = begin; q < begin + len; ++q) {
      const auto j = static_cast<std::size_t>(neighbours_[q]);
      const auto dw = kernel.gradient_ij(xi[j] - x_i, zeta[j] - z_i);
      dw_xi_ij_[q] = dw[0];
      dw_zeta_ij_[q] = dw[1];
    }
  }
  if (mismatched)
    throw std::logic_error("NeighbourList::build: the count and fill passes disagree on a pair");
}

}  // namespace bfsph::operators
