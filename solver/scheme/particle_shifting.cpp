#include "scheme/particle_shifting.hpp"

#include <cmath>

namespace bfsph::solver {

void particle_shifting(const operators::CorrectedGradient& gradient, const FreeSurface& fs,
                       const ShiftingInputs& in, std::span<double> d_xi, std::span<double> d_zeta,
                       std::span<double> u, std::span<double> v, std::span<double> grad_a,
                       std::span<double> grad_b, std::span<double> grad_c,
                       std::span<double> grad_d) {
  const auto& nl = gradient.neighbour_list();
  const auto n = nl.particle_count();
  const auto nb = nl.neighbours();
  const auto dw_xi = nl.dw_xi_ij(), dw_zeta = nl.dw_zeta_ij();
  const double diffusion = in.coefficient * in.h * in.speed * in.dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    d_xi[i] = d_zeta[i] = 0;
    if (in.kind[i] != 0 || diffusion <= 0) continue;
    double c_xi = 0, c_zeta = 0;
    bool near_surface = fs.flag[i] != 0;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
      const auto j = static_cast<std::size_t>(nb[k]);
      const double vol = in.volume[j];
      c_xi += vol * dw_xi[k];
      c_zeta += vol * dw_zeta[k];
      near_surface = near_surface || fs.flag[j] != 0;
    }
    double sx = -diffusion * c_xi, sz = -diffusion * c_zeta;
    // Only along the surface, on it and within a support of it (Sun et al. 2017, δ+-SPH): there
    // the support is cut by air, ∇C points inwards whatever the spacing, and its normal part would
    // push the near-surface layers outwards — the fluid swells and a surge front runs ahead.
    if (near_surface) {
      const double dot = sx * fs.normal_xi[i] + sz * fs.normal_zeta[i];
      sx -= dot * fs.normal_xi[i];
      sz -= dot * fs.normal_zeta[i];
    }
    const double len = std::hypot(sx, sz);
    if (len > in.cap) {
      sx *= in.cap / len;
      sz *= in.cap / len;
    }
    d_xi[i] = sx;
    d_zeta[i] = sz;
  }
  if (diffusion <= 0 || !in.velocity_correction) return;
  gradient.apply(u, grad_a, grad_b);
  gradient.apply(v, grad_c, grad_d);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (in.kind[i] != 0) continue;
    u[i] += d_xi[i] * grad_a[i] + d_zeta[i] * grad_b[i];
    v[i] += d_xi[i] * grad_c[i] + d_zeta[i] * grad_d[i];
  }
}

}  // namespace bfsph::solver
