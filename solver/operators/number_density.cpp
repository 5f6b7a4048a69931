#include "operators/number_density.hpp"

#include <cmath>

namespace bfsph::operators {

void number_density(const NeighbourList& nl, std::span<const double> volume, std::span<double> c) {
  const auto n = nl.particle_count();
  const auto nb = nl.neighbours();
  const auto& kernel = nl.kernel();
  const double w0 = kernel.value(0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double sum = volume[i] * w0;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k)
      sum += volume[static_cast<std::size_t>(nb[k])] * kernel.value(nl.distance_ij(i, k));
    c[i] = sum;
  }
}

double mean_interior_density_error(const NeighbourList& nl, std::span<const std::int32_t> kind,
                                   std::span<const std::int32_t> free_surface,
                                   std::span<const double> c, double c0) {
  const auto nb = nl.neighbours();
  const auto n = static_cast<std::int64_t>(nl.particle_count());
  double sum = 0;
  std::int64_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : sum, count)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (kind[i] != 0 || free_surface[i]) continue;
    bool interior = true;
    for (std::size_t k = nl.begin(i); k < nl.end(i) && interior; ++k)
      interior = !free_surface[static_cast<std::size_t>(nb[k])];
    if (!interior) continue;
    sum += c[i] / c0 - 1;
    ++count;
  }
  return count > 0 ? sum / static_cast<double>(count) : std::nan("");
}

double lattice_number_density(const Kernel& kernel, double dx) {
  const int reach = static_cast<int>(std::ceil(kernel.support_radius() / dx)) + 1;
  double sum = 0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b) sum += dx * dx * kernel.value(dx * std::hypot(a, b));
  return sum;
}

}  // namespace bfsph::operators
