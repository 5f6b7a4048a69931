#include "probes.hpp"

#include <cmath>
#include <limits>

#include "operators/kernels.hpp"

namespace bfsph::post {

ProbeReading probe_reading(const FluidParticles& fluid, double xi, double zeta,
                           const std::string& kernel_name, double h_over_dx, double dx) {
  const auto kernel = operators::Kernel::named(kernel_name, dx, h_over_dx);
  const double radius = kernel.support_radius();
  double weight = 0, u = 0, v = 0, p = 0;
  for (std::size_t j = 0; j < fluid.xi.size(); ++j) {
    const double dxi = xi - fluid.xi[j], dzeta = zeta - fluid.zeta[j];
    if (std::abs(dxi) >= radius || std::abs(dzeta) >= radius) continue;
    const double w = fluid.volume[j] * kernel.value(std::hypot(dxi, dzeta));
    weight += w;
    u += w * fluid.u[j];
    v += w * fluid.v[j];
    p += w * fluid.p[j];
  }
  if (!(weight >= 0.5)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  return {u / weight, v / weight, p / weight};
}

}  // namespace bfsph::post
