// ⟨Dφ⟩_i = Σ_j a_ij (φ_j − φ_i): every operator here is such a stencil over the neighbour list.
// Applying the stored weights is the only way an operator touches a field (docs/method.md).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

#include "operators/neighbour_list.hpp"

namespace bfsph::operators {

// a_ij is CSR-aligned with nl; out[i] = Σ_j a_ij (φ_j − φ_i). Throws std::invalid_argument on
// mismatched sizes.
void apply_stencil(const NeighbourList& nl, std::span<const double> a_ij,
                   std::span<const double> phi, std::span<double> out);

// The same for C stencils at once whose weights are evaluated, not stored: weight(i, k) returns
// the C weights of particle i's neighbour entry k, and out[c][i] = Σ_j weight(i, k)[c] (φ_j − φ_i).
template <std::size_t C, class Weight>
void apply_stencils(const NeighbourList& nl, const Weight& weight, std::span<const double> phi,
                    const std::array<std::span<double>, C>& out) {
  const std::size_t n = nl.particle_count();
  bool sizes = phi.size() == n;
  for (const auto& o : out) sizes = sizes && o.size() == n;
  if (!sizes) throw std::invalid_argument("apply_stencils: field or output size mismatch");
  const auto neighbours = nl.neighbours();
  const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < ni; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    std::array<double, C> sum{};
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::array<double, C> w = weight(i, k);
      const double d = phi[static_cast<std::size_t>(neighbours[k])] - phi[i];
      for (std::size_t c = 0; c < C; ++c) sum[c] += w[c] * d;
    }
    for (std::size_t c = 0; c < C; ++c) out[c][i] = sum[c];
  }
}

}  // namespace bfsph::operators
