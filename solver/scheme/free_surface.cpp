#include "scheme/free_surface.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace bfsph::solver {

namespace {

// The widest empty sector (radians) around particle i among neighbours that count in the colour
// function, over its whole support. The angle buffer is per thread and kept across steps, so a
// step allocates nothing once it has grown to the largest neighbourhood.
double largest_gap(const operators::NeighbourList& nl, std::span<const double> volume,
                   std::size_t i) {
  thread_local std::vector<double> angles;
  const auto nb = nl.neighbours();
  angles.clear();
  for (std::size_t k = nl.begin(i); k < nl.end(i); ++k)
    if (volume[static_cast<std::size_t>(nb[k])] > 0 && nl.distance_ij(i, k) > 0)
      angles.push_back(std::atan2(nl.zeta_ij(i, k), nl.xi_ij(i, k)));
  if (angles.empty()) return 2 * M_PI;
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * M_PI - angles.back();
  for (std::size_t a = 1; a < angles.size(); ++a) gap = std::max(gap, angles[a] - angles[a - 1]);
  return gap;
}

}  // namespace

void detect_free_surface(const operators::NeighbourList& nl, std::span<const double> volume,
                         std::span<const std::int32_t> kind, std::span<const double> dh,
                         double threshold, double certain_threshold, double gradient_threshold,
                         double open_sector_degrees, std::span<const double> density, double c0,
                         FreeSurface& out) {
  const auto n = nl.particle_count();
  out.position_divergence.assign(n, 0.0);
  out.normal_x.assign(n, 0.0);
  out.normal_y.assign(n, 0.0);
  out.normal_xi.assign(n, 0.0);
  out.normal_zeta.assign(n, 0.0);
  out.flag.assign(n, 0);
  out.depth.assign(n, 0.0);
  const auto nb = nl.neighbours();
  const auto dw_xi = nl.dw_xi_ij(), dw_zeta = nl.dw_zeta_ij();
  std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] != 0) continue;
    double div = 0, c_xi = 0, c_zeta = 0;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
      const double v = volume[static_cast<std::size_t>(nb[k])];
      div += v * (nl.xi_ij(i, k) * dw_xi[k] + nl.zeta_ij(i, k) * dw_zeta[k]);
      c_xi += v * dw_xi[k];
      c_zeta += v * dw_zeta[k];
    }
    out.position_divergence[i] = div;
    // ∇C points into the fluid; the outward normal is its opposite. Physical: J∇̂C.
    const double gx = c_xi - dh[i] * c_zeta, gy = c_zeta;
    const double norm = std::hypot(gx, gy), norm_c = std::hypot(c_xi, c_zeta);
    if (norm > 0) {
      out.normal_x[i] = -gx / norm;
      out.normal_y[i] = -gy / norm;
    }
    if (norm_c > 0) {
      out.normal_xi[i] = -c_xi / norm_c;
      out.normal_zeta[i] = -c_zeta / norm_c;
    }
    const double measure = density.empty() ? div : 2 * density[i] / c0;
    const bool one_sided = gradient_threshold > 0 && norm_c * nl.kernel().h > gradient_threshold;
    if (measure < threshold || one_sided) out.flag[i] = 1;
  }
  // A low ∇·r alone also flags interior particles of a disordered region, and a Dirichlet value
  // inside the fluid punches a hole in the pressure field. Candidates are confirmed by the scan
  // region of Marrone et al. (CMAME 199, 2010, 1553): an empty umbrella of radius h just outside
  // the particle along its normal. Fairly isolated particles (∇·r < 1) need no confirmation.
  const double h = nl.kernel().h;
  const double reach = std::sqrt(2.0) * h;
  const double certain = certain_threshold;
  out.candidate.assign(out.flag.begin(), out.flag.end());
  const double shield = h;  // 1.5 dx for the default h = 1.5 dx
  const double open_sector = open_sector_degrees * M_PI / 180;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::size_t i = 0; i < n; ++i) {
    if (!out.flag[i]) continue;
    const double nx = out.normal_xi[i], nz = out.normal_zeta[i];
    bool blocked = false;
    const double measure = density.empty() ? out.position_divergence[i] : 2 * density[i] / c0;
    if (measure >= certain && (nx != 0 || nz != 0)) {
      for (std::size_t k = nl.begin(i); k < nl.end(i) && !blocked; ++k) {
        const auto j = static_cast<std::size_t>(nb[k]);
        if (volume[j] <= 0) continue;
        // A candidate farther than 1.5 dx does not shield i: a surface layer that has peeled off
        // would otherwise hide the layer facing the gap, which then got no Dirichlet value and
        // carried an odd-even pressure noise (dam break, L/dx = 40, t ≈ 0.2 s).
        const double xi_ij = nl.xi_ij(i, k), zeta_ij = nl.zeta_ij(i, k);
        const double distance_ij = nl.distance_ij(i, k);
        if (out.candidate[j] && distance_ij > shield) continue;
        const double along = xi_ij * nx + zeta_ij * nz;
        const double across = -xi_ij * nz + zeta_ij * nx;
        if (distance_ij >= reach)
          blocked = std::hypot(across, along - h) < h;
        else
          blocked = std::abs(across) + std::abs(along - h) < h;
      }
    }
    // The umbrella looks along one direction only. A particle at the back of a clump in a thin,
    // torn bore layer had a neighbour in its umbrella and a void behind it; as an interior
    // particle it took up the clump's compression, and the one-sided gradient of that pressure
    // drove it further into the clump (CADAM, dx = 0.04, t = 1.78 s: 4.5 → 6.5 m/s). An empty
    // sector anywhere in the support marks the surface as well.
    if (blocked && open_sector > 0) blocked = largest_gap(nl, volume, i) < open_sector;
    out.flag[i] = blocked ? 0 : 1;
    count += blocked ? 0 : 1;
  }
  out.count = count;
}

void no_free_surface(std::size_t n, FreeSurface& out) {
  for (auto* v : {&out.position_divergence, &out.normal_x, &out.normal_y, &out.normal_xi,
                  &out.normal_zeta, &out.depth})
    v->assign(n, 0.0);
  out.flag.assign(n, 0);
  out.candidate.assign(n, 0);
  out.count = 0;
}

void surface_depth(std::span<const double> volume, double dx, FreeSurface& fs) {
  const auto n = fs.flag.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!fs.flag[i]) continue;
    // Half the extent of the particle's dx × (V/dx) cell along the outward normal.
    const double height = volume[i] / dx;
    fs.depth[i] = 0.5 * height;
  }
}

void advance_surface_level(std::span<const std::int32_t> free_surface, std::span<const double> v,
                           double rho_g, double dt, std::span<double> surface_q) {
  const auto n = static_cast<std::int64_t>(free_surface.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (free_surface[i]) surface_q[i] += rho_g * dt * v[i];
  }
}

}  // namespace bfsph::solver
