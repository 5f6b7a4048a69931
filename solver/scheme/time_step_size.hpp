// Δt = min(Δt_max, C dx / max|û|, K dx²/ν, A √(dx / max|a|)), û = (u, v − h′u) the velocity in
// the computational plane, where particles move (docs/method.md, "Time-step size").
#pragma once

#include <cstdint>
#include <span>

namespace bfsph::solver {

struct TimeStepLimits {
  double cfl = 0.2, viscous_number = 0.1, acceleration_number = 0.25, dt_max = 1e-2;
};

struct TimeStepSize {
  double dt = 0;
  double max_speed = 0;         // of û, for the shifting coefficient and the log
  const char* limited_by = "";  // "cfl" | "viscous" | "acceleration" | "dt_max"
};

// accel_*: (uⁿ⁺¹ − uⁿ)/Δt of the step just taken (zero on the first step).
TimeStepSize time_step_size(std::span<const std::int32_t> kind, std::span<const double> u,
                            std::span<const double> v, std::span<const double> dh,
                            std::span<const double> accel_x, std::span<const double> accel_y,
                            double dx, double nu, const TimeStepLimits& limits);

}  // namespace bfsph::solver
