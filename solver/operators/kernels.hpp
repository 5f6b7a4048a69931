// w = σ/h² f(r/h): Wendland C2 f = (1 − q/2)⁴(2q + 1), σ = 7/4π, support 2h; quintic, support 3h.
// Wendland, Adv. Comput. Math. 4 (1995) 389; quintic spline: Morris et al., JCP 136 (1997) 214.
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace bfsph::operators {

// h = k·dx with k = 1.5: the Wendland support 2h = 3 dx holds ~28 neighbours, enough for the
// 5 unknowns of SPH(2) to stay well conditioned on disordered particles.
inline constexpr double kDefaultSmoothingRatio = 1.5;

constexpr double smoothing_length(double dx, double ratio = kDefaultSmoothingRatio) {
  return ratio * dx;
}

inline double wendland_c2(double r, double h) {
  const double q = r / h;
  if (q >= 2.0) return 0.0;
  const double s = 1.0 - 0.5 * q;
  const double s2 = s * s;
  return 7.0 / (4.0 * std::numbers::pi * h * h) * s2 * s2 * (2.0 * q + 1.0);
}

// dw/dr.
inline double wendland_c2_dr(double r, double h) {
  const double q = r / h;
  if (q >= 2.0) return 0.0;
  const double s = 1.0 - 0.5 * q;
  return -5.0 * 7.0 / (4.0 * std::numbers::pi * h * h * h) * q * s * s * s;
}

inline double quintic_spline(double r, double h) {
  const double q = r / h;
  if (q >= 3.0) return 0.0;
  const auto p5 = [](double s) { return s * s * s * s * s; };
  double f = p5(3.0 - q);
  if (q < 2.0) f -= 6.0 * p5(2.0 - q);
  if (q < 1.0) f += 15.0 * p5(1.0 - q);
  return 7.0 / (478.0 * std::numbers::pi * h * h) * f;
}

// dw/dr.
inline double quintic_spline_dr(double r, double h) {
  const double q = r / h;
  if (q >= 3.0) return 0.0;
  const auto p4 = [](double s) { return s * s * s * s; };
  double f = p4(3.0 - q);
  if (q < 2.0) f -= 6.0 * p4(2.0 - q);
  if (q < 1.0) f += 15.0 * p4(1.0 - q);
  return -5.0 * 7.0 / (478.0 * std::numbers::pi * h * h * h) * f;
}

enum class KernelKind { wendland_c2, quintic_spline };

struct Kernel {
  KernelKind kind = KernelKind::wendland_c2;
  double h = 1.0;

  static Kernel from_spacing(double dx, KernelKind kind = KernelKind::wendland_c2,
                             double ratio = kDefaultSmoothingRatio) {
    return Kernel{kind, smoothing_length(dx, ratio)};
  }
  // The kernel a case names (particles.kernel: "wendland_c2" or "quintic_spline").
  static Kernel named(const std::string& name, double dx, double ratio) {
    return from_spacing(
        dx, name == "quintic_spline" ? KernelKind::quintic_spline : KernelKind::wendland_c2, ratio);
  }

  double support_radius() const { return kind == KernelKind::wendland_c2 ? 2.0 * h : 3.0 * h; }

  double value(double r) const {
    return kind == KernelKind::wendland_c2 ? wendland_c2(r, h) : quintic_spline(r, h);
  }

  double dr(double r) const {
    return kind == KernelKind::wendland_c2 ? wendland_c2_dr(r, h) : quintic_spline_dr(r, h);
  }

  // ∇w_ij := ∇_i w(|r_i − r_j|) = −w′(|r_ij|) r_ij/|r_ij| for r_ij = r_j − r_i: it points from i
  // towards j, so Σ_j V_j φ_ij ∇w_ij is the standard SPH gradient with a positive sign. Zero for
  // coincident particles (w′(0) = 0), so no division by zero can leak into the operators.
  std::array<double, 2> gradient_ij(double xi_ij, double zeta_ij) const {
    const double r = std::sqrt(xi_ij * xi_ij + zeta_ij * zeta_ij);
    if (r <= 0.0) return {0.0, 0.0};
    const double s = -dr(r) / r;
    return {s * xi_ij, s * zeta_ij};
  }
};

}  // namespace bfsph::operators
