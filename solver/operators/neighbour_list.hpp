// S_i = { j ≠ i : |r_j − r_i| < support }, with ∇w_ij cached per pair and r_ij = r_j − r_i, |r_ij|.
// Cell-linked list (Hockney & Eastwood 1988) in the computational plane (ξ, ζ); docs/method.md.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "operators/kernels.hpp"

namespace bfsph::operators {

// Compressed-row neighbour list: the neighbours of particle i are entries offsets[i] ..
// offsets[i+1]-1 of every pair array, ordered by cell so that a rebuild on the same positions is
// bit-identical. Rebuilt once per step; buffers are reused, so a rebuild allocates nothing unless
// the particle or pair count grows beyond what an earlier build held.
class NeighbourList {
 public:
  explicit NeighbourList(Kernel kernel = {}) : kernel_(kernel) {}

  // Throws std::invalid_argument on mismatched sizes or non-finite positions, and
  // std::runtime_error when the particle cloud spans more cells than a dense grid can hold
  // (a particle escaped to infinity: a solver bug, not a neighbourhood).
  void build(std::span<const double> xi, std::span<const double> zeta);

  const Kernel& kernel() const { return kernel_; }
  void set_kernel(Kernel kernel) { kernel_ = kernel; }

  std::size_t particle_count() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  std::size_t pair_count() const { return offsets_.empty() ? 0 : offsets_.back(); }
  std::size_t begin(std::size_t i) const { return offsets_[i]; }
  std::size_t end(std::size_t i) const { return offsets_[i + 1]; }

  std::span<const std::size_t> offsets() const { return offsets_; }
  std::span<const std::int32_t> neighbours() const { return neighbours_; }
  // r_ij = r_j − r_i and |r_ij| of particle i's neighbour entry k, from the positions of the last
  // build (kept: 16 bytes per particle where three arrays per pair cost 24 bytes per pair); the
  // same arithmetic as the search's, so the same values to the bit.
  double xi_ij(std::size_t i, std::size_t k) const { return xi_[neighbours_[k]] - xi_[i]; }
  double zeta_ij(std::size_t i, std::size_t k) const { return zeta_[neighbours_[k]] - zeta_[i]; }
  double distance_ij(std::size_t i, std::size_t k) const {
    const double dx = xi_ij(i, k), dz = zeta_ij(i, k);
    return std::sqrt(dx * dx + dz * dz);
  }
  std::span<const double> dw_xi_ij() const { return dw_xi_ij_; }
  std::span<const double> dw_zeta_ij() const { return dw_zeta_ij_; }

  // How often a build had to grow a buffer; stays constant over steady-state rebuilds.
  std::size_t buffer_growths() const { return buffer_growths_; }

 private:
  template <class T>
  void resize_counted(std::vector<T>& v, std::size_t n);

  Kernel kernel_;
  std::vector<std::size_t> offsets_;
  std::vector<std::int32_t> neighbours_;
  std::vector<double> xi_, zeta_;  // positions at the last build
  std::vector<double> dw_xi_ij_, dw_zeta_ij_;

  // Cell-sorted copies of the positions: the inner search loop then reads contiguous memory.
  std::vector<std::size_t> cell_of_, cell_start_;
  std::vector<std::int32_t> cell_particle_;
  std::vector<double> cell_xi_, cell_zeta_;
  std::vector<std::size_t> fill_;
  std::size_t buffer_growths_ = 0;
};

}  // namespace bfsph::operators
