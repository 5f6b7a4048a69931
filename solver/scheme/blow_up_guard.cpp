#include "scheme/blow_up_guard.hpp"

#include <cmath>

namespace bfsph::solver {

std::optional<std::size_t> first_non_finite(std::span<const std::int32_t> kind,
                                            std::span<const double> u, std::span<const double> v,
                                            std::span<const double> p) {
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (kind[i] == 0 && !(std::isfinite(u[i]) && std::isfinite(v[i]) && std::isfinite(p[i])))
      return i;
  return std::nullopt;
}

std::optional<std::size_t> fastest_fluid_particle(std::span<const std::int32_t> kind,
                                                  std::span<const double> u,
                                                  std::span<const double> v) {
  std::optional<std::size_t> fastest;
  double top = -1;
  for (std::size_t i = 0; i < kind.size(); ++i) {
    const double speed = std::hypot(u[i], v[i]);
    if (kind[i] == 0 && speed > top) top = speed, fastest = i;
  }
  return fastest;
}

}  // namespace bfsph::solver
