#include "scheme/particle_motion.hpp"

#include <cmath>

#include "scheme/bed_contact.hpp"

namespace bfsph::solver {

MotionResult move_particles(std::span<const std::int32_t> kind, std::span<const double> dh,
                            std::span<const double> d_xi, std::span<const double> d_zeta,
                            const Constants& c, double dt, std::span<double> xi,
                            std::span<double> zeta, std::span<double> u, std::span<double> v) {
  MotionResult r;
  const double margin = 0.1 * c.dx;
  const double reach = c.wall_layers * c.dx;
  std::size_t corrections = 0;
  std::int64_t escaped = -1;
#pragma omp parallel for schedule(static) reduction(+ : corrections)
  for (std::size_t i = 0; i < kind.size(); ++i) {
    if (kind[i] != 0) continue;
    double x = xi[i] + dt * u[i] + d_xi[i];
    double z = zeta[i] + dt * (v[i] - dh[i] * u[i]) + d_zeta[i];
    // Water may splash above the side walls (their particles end at `height`, the clamp below
    // does not); only a particle ten times that high has really run away.
    if (!(z > -reach && x > c.x_min - reach && x < c.x_max + reach && z < 10 * c.height)) {
#pragma omp critical
      if (escaped < 0 || static_cast<std::int64_t>(i) < escaped)
        escaped = static_cast<std::int64_t>(i);
      continue;
    }
    if (z < margin) {
      z = margin;
      if (v[i] - dh[i] * u[i] < 0) remove_bed_normal_velocity(dh[i], u[i], v[i]);
      ++corrections;
    }
    // A lid clamps like the bed: put back inside, keeping only the velocity along it.
    if (c.lid && z > c.height - margin) {
      z = c.height - margin;
      if (v[i] - dh[i] * u[i] > 0) remove_bed_normal_velocity(dh[i], u[i], v[i]);
      ++corrections;
    }
    if (x < c.x_min + margin) {
      x = c.x_min + margin;
      if (u[i] < 0) u[i] = 0;
      ++corrections;
    } else if (x > c.x_max - margin) {
      x = c.x_max - margin;
      if (u[i] > 0) u[i] = 0;
      ++corrections;
    }
    xi[i] = x;
    zeta[i] = z;
  }
  r.wall_corrections = corrections;
  r.escaped = escaped;
  if (escaped >= 0) {
    const auto i = static_cast<std::size_t>(escaped);
    const double x = xi[i] + dt * u[i], z = zeta[i] + dt * (v[i] - dh[i] * u[i]);
    if (!std::isfinite(x) || !std::isfinite(z))
      r.escape_cause = "its position became NaN/Inf";
    else if (z <= -reach)
      r.escape_cause = "it went below the wall layers (zeta = " + std::to_string(z) + ")";
    else if (z >= 10 * c.height)
      r.escape_cause = "it rose above ten times the wall height (zeta = " + std::to_string(z) + ")";
    else
      r.escape_cause = "it went through a side wall (xi = " + std::to_string(x) + ")";
  }
  return r;
}

}  // namespace bfsph::solver
