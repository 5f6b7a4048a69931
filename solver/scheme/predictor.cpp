#include "scheme/predictor.hpp"

#include <cmath>
#include <cstdint>

namespace bfsph::solver {

std::size_t predict_velocity(const operators::TransformedOperators& ops, const PredictorInputs& in,
                             std::span<double> lap_u, std::span<double> lap_v,
                             std::span<double> u_star, std::span<double> v_star) {
  const bool viscous = in.nu > 0;
  if (viscous) {
    ops.laplacian(in.u, lap_u);
    ops.laplacian(in.v, lap_v);
  }
  const auto& nl = ops.neighbours();
  const auto a = ops.laplacian_ij();
  const auto n = static_cast<std::int64_t>(in.kind.size());
  std::size_t limited = 0;
#pragma omp parallel for schedule(static) reduction(+ : limited)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (in.kind[i] != 0) {
      u_star[i] = 0;
      v_star[i] = 0;
      continue;
    }
    double step = viscous ? in.dt * in.nu : 0.0;
    if (viscous) {
      double d = 0;
      for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) d += a[k];
      if (step * std::abs(d) > 1) {
        step = d > 0 ? 1 / d : 0.0;
        ++limited;
      }
    }
    u_star[i] = in.u[i] + (viscous ? step * lap_u[i] : 0.0);
    v_star[i] = in.v[i] + (viscous ? step * lap_v[i] : 0.0);
  }
  return limited;
}

}  // namespace bfsph::solver
