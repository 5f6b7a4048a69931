#include "density_check.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "operators/kernels.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/number_density.hpp"

namespace bfsph::post {

// The solver's own measure (operators/number_density.hpp) on the snapshot's particles: the same
// neighbour list, sum and interior criterion as the conservation check of every step.
double mean_density_error(const PointSet& fluid, std::span<const std::int32_t> free_surface,
                          const PointSet& fixed, const std::string& kernel_name, double h_over_dx,
                          double dx) {
  if (fluid.xi.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto kernel = operators::Kernel::named(kernel_name, dx, h_over_dx);
  const std::size_t n_fluid = fluid.xi.size(), n = n_fluid + fixed.xi.size();
  std::vector<double> xi(fluid.xi.begin(), fluid.xi.end()),
      zeta(fluid.zeta.begin(), fluid.zeta.end()), volume(fluid.volume.begin(), fluid.volume.end());
  xi.insert(xi.end(), fixed.xi.begin(), fixed.xi.end());
  zeta.insert(zeta.end(), fixed.zeta.begin(), fixed.zeta.end());
  volume.insert(volume.end(), fixed.volume.begin(), fixed.volume.end());
  std::vector<std::int32_t> kind(n, 1), surface(n, 0);
  for (std::size_t i = 0; i < n_fluid; ++i) {
    kind[i] = 0;
    surface[i] = i < free_surface.size() ? free_surface[i] : 0;
  }
  operators::NeighbourList neighbours(kernel);
  neighbours.build(xi, zeta);
  std::vector<double> c(n);
  operators::number_density(neighbours, volume, c);
  return operators::mean_interior_density_error(neighbours, kind, surface, c,
                                                operators::lattice_number_density(kernel, dx));
}

}  // namespace bfsph::post
