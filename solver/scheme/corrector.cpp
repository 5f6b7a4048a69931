#include "scheme/corrector.hpp"

#include <algorithm>
#include <limits>

namespace bfsph::solver {

void extremum_centre(const operators::NeighbourList& nl, std::span<const std::int32_t> kind,
                     std::span<const std::int32_t> free_surface, std::span<const double> q,
                     std::span<double> centre) {
  const auto nb = nl.neighbours();
  const auto n = static_cast<std::int64_t>(nl.particle_count());
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    centre[i] = q[i];
    if (kind[i] != 0 || free_surface[i]) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
      const auto j = static_cast<std::size_t>(nb[k]);
      if (kind[j] != 0) continue;
      lo = std::min(lo, q[j]);
      hi = std::max(hi, q[j]);
    }
    if (lo <= hi) centre[i] = std::clamp(q[i], lo, hi);  // else: no fluid neighbour
  }
}

void correct_velocity(const operators::TransformedOperators& ops, const CorrectorInputs& in,
                      std::span<double> dqdx, std::span<double> dqdy, std::span<double> dpdx,
                      std::span<double> dpdy, std::span<double> u, std::span<double> v) {
  if (in.limit_extrema) {
    // dpdx holds q̂ for a moment: the gradient about it goes to dqdx, dqdy.
    extremum_centre(ops.neighbours(), in.kind, in.free_surface, in.q, dpdx);
    ops.gradient_about(in.q, dpdx, dqdx, dqdy);
  } else {
    ops.gradient(in.q, dqdx, dqdy);
  }
  ops.gradient(in.p, dpdx, dpdy);
  const double factor = in.dt / in.rho;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < in.kind.size(); ++i) {
    if (in.kind[i] != 0) continue;
    const bool exact = !in.gradient_fallback[i];
    const double gx = exact ? dqdx[i] : dpdx[i];
    const double gy = exact ? dqdy[i] : dpdy[i] + in.rho * in.g;
    u[i] = in.u_star[i] - factor * gx;
    v[i] = in.v_star[i] - factor * gy;
  }
}

}  // namespace bfsph::solver
