// ∇φ = J∇̂φ, ∇·u = u_ξ − h′u_ζ + v_ζ, ∇²φ = c·D̂φ over the curved bed h = 0.1 sin 2πx.
// Fujioka, Tsuji, Mitsume & Asai eqs. (5)–(8): exact for quadratics in (ξ, ζ), else convergent.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bed_scene.hpp"

namespace bfsph::operators {
namespace {

// φ = a + bξ + cζ + dξ² + eξζ + fζ² and its exact physical derivatives through J and c.
struct QuadraticCase {
  double b = -0.7, c = 1.3, d = 2.1, e = -1.4, f = 0.9;
  double phi(double x, double z) const {
    return 0.5 + b * x + c * z + d * x * x + e * x * z + f * z * z;
  }
  double phi_xi(double x, double z) const { return b + 2 * d * x + e * z; }
  double phi_zeta(double x, double z) const { return c + e * x + 2 * f * z; }
  double lap(double x, double z) const {
    const double h1 = bed_dh(x), h2 = bed_d2h(x);
    return -h2 * phi_zeta(x, z) + 2 * d - 2 * h1 * e + (1 + h1 * h1) * 2 * f;
  }
};

void expect_quadratic_exact(const BedScene& s) {
  const QuadraticCase q;
  const auto phi = s.sample([&](double x, double z) { return q.phi(x, z); });
  const std::size_t n = phi.size();
  std::vector<double> gx(n), gy(n), lap(n), div(n);
  s.ops.gradient(phi, gx, gy);
  s.ops.laplacian(phi, lap);
  ASSERT_GT(s.interior.size(), 100u);
  double worst_grad = 0.0, worst_lap = 0.0;
  for (std::size_t i : s.interior) {
    const double x = s.particles.xi[i], z = s.particles.zeta[i];
    const double ex_x = q.phi_xi(x, z) - bed_dh(x) * q.phi_zeta(x, z), ex_y = q.phi_zeta(x, z);
    worst_grad = std::max(
        worst_grad, std::hypot(gx[i] - ex_x, gy[i] - ex_y) / std::max(1.0, std::hypot(ex_x, ex_y)));
    worst_lap =
        std::max(worst_lap, std::abs(lap[i] - q.lap(x, z)) / std::max(1.0, std::abs(q.lap(x, z))));
  }
  EXPECT_LE(worst_grad, 1e-10);
  EXPECT_LE(worst_lap, 1e-10);
}

TEST(TransformedOperators, QuadraticInComputationalPlaneIsExactOnUniformSeeding) {
  // The paper's setting: uniform in ξ–ζ, corrected gradient (exact here by lattice symmetry).
  expect_quadratic_exact(BedScene(30, 0.0, FirstDerivative::corrected_gradient));
}

TEST(TransformedOperators, SecondOrderGradientMakesQuadraticsExactOnJitteredSeeding) {
  expect_quadratic_exact(BedScene(30, 0.25, FirstDerivative::second_order));
}

TEST(TransformedOperators, DivergenceIsGradientComponentsAdded) {
  const BedScene s(24, 0.2, FirstDerivative::corrected_gradient);
  const auto u = s.sample([](double x, double z) { return std::sin(x + 2 * z); });
  const auto v = s.sample([](double x, double z) { return x * x - z; });
  const std::size_t n = u.size();
  std::vector<double> ux(n), uy(n), vx(n), vy(n), div(n), gxi(n), gzeta(n);
  s.ops.divergence(u, v, div);
  s.ops.gradient(u, ux, uy);
  s.ops.gradient(v, vx, vy);
  // u_ξ − h′u_ζ + v_ζ from the computational-plane corrected gradient, evaluated directly.
  std::vector<double> u_xi(n), u_zeta(n), v_xi(n), v_zeta(n);
  s.geometry.gradient().apply(u, u_xi, u_zeta);
  s.geometry.gradient().apply(v, v_xi, v_zeta);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(div[i], ux[i] + vy[i], 1e-12 * (1 + std::abs(div[i])));
    EXPECT_NEAR(div[i], u_xi[i] - s.dh[i] * u_zeta[i] + v_zeta[i], 1e-11 * (1 + std::abs(div[i])));
  }
}

TEST(TransformedOperators, LaplacianWeightsEqualCDotDHat) {
  const BedScene s(24, 0.2, FirstDerivative::corrected_gradient);
  const auto phi = s.sample([](double x, double z) { return std::cos(2 * x) * std::exp(z); });
  const std::size_t n = phi.size();
  std::vector<double> lap(n), gxi(n), gzeta(n), xx(n), zz(n), xz(n);
  s.ops.laplacian(phi, lap);
  s.geometry.gradient().apply(phi, gxi, gzeta);
  s.geometry.second_derivatives().apply(phi, xx, zz, xz);
  for (std::size_t i = 0; i < n; ++i) {
    const double c_dot_d =
        -s.d2h[i] * gzeta[i] + xx[i] - 2 * s.dh[i] * xz[i] + (1 + s.dh[i] * s.dh[i]) * zz[i];
    EXPECT_NEAR(lap[i], c_dot_d, 1e-11 * (1 + std::abs(c_dot_d)));
  }
}

// Over h ≡ 0 the operators are the computational plane's own: the gradient pairs are the corrected
// gradient's to the bit and the Laplacian is ∂ξξ + ∂ζζ of SPH(2).
TEST(TransformedOperators, FlatBedUsesTheComputationalPlaneWeightsThemselves) {
  const double dx = 1.0 / 20;
  auto particles = test::make_lattice(20, 20, dx, 0.2, 7);
  NeighbourList nl;
  nl.set_kernel(Kernel::from_spacing(dx));
  nl.build(particles.xi, particles.zeta);
  Sph2Geometry geometry;
  geometry.update(nl, particles.volume);
  const std::vector<double> zero(particles.xi.size(), 0.0);
  TransformedOperators ops;
  ops.update(geometry, zero, zero);
  ASSERT_TRUE(ops.flat());
  const auto lap = ops.laplacian_ij();
  const auto& sph2 = geometry.second_derivatives();
  const auto& gradient = geometry.gradient();
  for (std::size_t i = 0; i < nl.particle_count(); ++i)
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
      const auto w = sph2.weights_ij(i, k);
      ASSERT_DOUBLE_EQ(lap[k], w.xixi + w.zetazeta);
      ASSERT_EQ(ops.gradient_ij(i, k)[0], gradient.weight_ij(i, k)[0]);
      ASSERT_EQ(ops.gradient_ij(i, k)[1], gradient.weight_ij(i, k)[1]);
    }
  // A bed anywhere non-flat switches the combination back on, at that particle only.
  std::vector<double> dh = zero;
  dh[3] = 1e-3;
  ops.update(geometry, dh, zero);
  EXPECT_FALSE(ops.flat());
  const std::size_t k = nl.begin(3);
  ASSERT_LT(k, nl.end(3));
  const auto g = gradient.weight_ij(3, k);
  EXPECT_EQ(ops.gradient_ij(3, k)[0], g[0] - 1e-3 * g[1]);
  const auto w = sph2.weights_ij(3, k);
  const double expected = w.xixi - 2e-3 * w.xizeta + (1 + 1e-6) * w.zetazeta;
  EXPECT_NEAR(ops.laplacian_ij()[k], expected, 1e-14 * std::abs(expected));
  EXPECT_NE(ops.laplacian_ij()[k], w.xixi + w.zetazeta);
}

// Errors of the physical gradient and Laplacian for φ = eˣ sin y, y = ζ + h(ξ); ∇²φ = 0, so the
// Laplacian error is measured against the size of its terms, ‖φ_xx‖ = ‖φ‖.
std::pair<double, double> smooth_field_errors(std::size_t n_side, double jitter,
                                              FirstDerivative first) {
  const BedScene s(n_side, jitter, first);
  const auto phi = s.sample([](double x, double z) { return std::exp(x) * std::sin(z + bed(x)); });
  const std::size_t n = phi.size();
  std::vector<double> gx(n), gy(n), lap(n);
  s.ops.gradient(phi, gx, gy);
  s.ops.laplacian(phi, lap);
  double e_grad = 0, n_grad = 0, e_lap = 0, n_lap = 0;
  for (std::size_t i : s.interior) {
    const double x = s.particles.xi[i], y = s.particles.zeta[i] + bed(x);
    const double ex = std::exp(x) * std::sin(y), ey = std::exp(x) * std::cos(y);
    e_grad += std::pow(gx[i] - ex, 2) + std::pow(gy[i] - ey, 2);
    n_grad += ex * ex + ey * ey;
    e_lap += lap[i] * lap[i];
    n_lap += ex * ex;
  }
  return {std::sqrt(e_grad / n_grad), std::sqrt(e_lap / n_lap)};
}

TEST(TransformedOperators, SmoothPhysicalFieldConverges) {
  for (double jitter : {0.0, 0.2}) {
    for (FirstDerivative first :
         {FirstDerivative::corrected_gradient, FirstDerivative::second_order}) {
      const auto [g1, l1] = smooth_field_errors(20, jitter, first);
      const auto [g2, l2] = smooth_field_errors(40, jitter, first);
      SCOPED_TRACE(testing::Message() << "jitter " << jitter << " grad " << g1 << " -> " << g2
                                      << " lap " << l1 << " -> " << l2);
      EXPECT_LT(g2, g1);
      EXPECT_LT(l2, l1);
      // Regular seeding: second order for both; jittered: at least first order.
      const double min_ratio = jitter == 0.0 ? 3.0 : 1.8;
      EXPECT_GT(g1 / g2, min_ratio);
      EXPECT_GT(l1 / l2, min_ratio);
      EXPECT_LT(l2, jitter == 0.0 ? 0.03 : 0.1);
    }
  }
}

}  // namespace
}  // namespace bfsph::operators
