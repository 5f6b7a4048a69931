#include "surface_profile.hpp"

#include <cmath>
#include <cstddef>

namespace bfsph::post {

SurfaceProfile surface_profile(std::span<const double> x, std::span<const double> volume,
                               double x_min, double x_max, double dx) {
  const auto columns = static_cast<std::size_t>(std::llround((x_max - x_min) / dx));
  std::vector<double> area(columns, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double c = std::floor((x[i] - x_min) / dx);
    // Half-open as gauge_depth_vol: x = x_max lies in no column.
    if (c >= 0 && c < static_cast<double>(columns)) area[static_cast<std::size_t>(c)] += volume[i];
  }
  SurfaceProfile p;
  for (std::size_t k = 1; k < columns; ++k) {
    p.x.push_back(x_min + static_cast<double>(k) * dx);
    p.depth.push_back((area[k - 1] + area[k]) / (2 * dx));
  }
  return p;
}

}  // namespace bfsph::post
