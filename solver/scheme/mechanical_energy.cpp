#include "scheme/mechanical_energy.hpp"

#include <cstdio>

namespace bfsph::solver {

namespace {

template <class F>
double fluid_sum(std::span<const std::int32_t> kind, std::span<const double> volume, F&& f) {
  double sum = 0;
  const auto n = static_cast<std::int64_t>(kind.size());
#pragma omp parallel for schedule(static) reduction(+ : sum)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (kind[i] == 0) sum += volume[i] * f(i);
  }
  return sum;
}

}  // namespace

double kinetic_energy(std::span<const std::int32_t> kind, std::span<const double> volume,
                      double rho, std::span<const double> u, std::span<const double> v) {
  return 0.5 * rho *
         fluid_sum(kind, volume, [&](std::size_t i) { return u[i] * u[i] + v[i] * v[i]; });
}

double potential_energy(std::span<const std::int32_t> kind, std::span<const double> volume,
                        double rho, double g, std::span<const double> y, double y_ref) {
  return rho * g * fluid_sum(kind, volume, [&](std::size_t i) { return y[i] - y_ref; });
}

double potential_energy_change(std::span<const std::int32_t> kind, std::span<const double> volume,
                               double rho, double g, std::span<const double> a,
                               std::span<const double> b, std::span<const double> c) {
  return rho * g * fluid_sum(kind, volume, [&](std::size_t i) {
           return a[i] + (b.empty() ? 0.0 : b[i] * c[i]);
         });
}

std::string EnergyBudget::describe() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "pressure %+.4g, shifting %+.4g, viscosity and friction %+.4g, bed contact "
                "%+.4g, collision %+.4g, wall clamp %+.4g J/m",
                pressure, shifting, viscosity, bed_contact, collision, wall_clamp);
  return line;
}

}  // namespace bfsph::solver
