// ⟨∇φ⟩ exact for linear φ; SPH(2) [φ_ξξ, φ_ζζ, φ_ξζ] exact for quadratic φ on disordered particles.
// Fujioka, Tsuji, Mitsume & Asai eqs. (10)–(17); the stencil weights reproduce the direct formulas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "operators/sph2_geometry.hpp"
#include "particle_lattice.hpp"

namespace bfsph::operators {
namespace {

using test::make_lattice;

struct Quadratic {
  double a, b, c, d, e, f;  // a + bξ + cζ + dξ² + eξζ + fζ²
  double operator()(double x, double z) const {
    return a + b * x + c * z + d * x * x + e * x * z + f * z * z;
  }
  double dxi(double x, double z) const { return b + 2 * d * x + e * z; }
  double dzeta(double x, double z) const { return c + e * x + 2 * f * z; }
};

class Exactness : public ::testing::Test {
 protected:
  void SetUp() override {
    // 28 × 28 particles at dx = 1/28, jittered ±25 %: interior particles sit ≥ 3.5 dx from the
    // edge.
    particles_ = make_lattice(28, 28, 1.0 / 28, 0.25, 2024);
    nl_.set_kernel(Kernel::from_spacing(particles_.dx));
    nl_.build(particles_.xi, particles_.zeta);
    geometry_.update(nl_, particles_.volume);
    interior_ = test::inside(particles_, 4.0 * particles_.dx, 1.0 - 4.0 * particles_.dx);
  }
  std::vector<double> sample(const auto& f) const {
    std::vector<double> v(particles_.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = f(particles_.xi[i], particles_.zeta[i]);
    return v;
  }
  test::ParticleSet particles_;
  NeighbourList nl_;
  Sph2Geometry geometry_;
  std::vector<std::size_t> interior_;
};

TEST_F(Exactness, CorrectedGradientReproducesLinearFields) {
  ASSERT_GT(interior_.size(), 300u);
  const auto phi = sample([](double x, double z) { return 1.5 + 2.0 * x - 3.0 * z; });
  std::vector<double> gx(phi.size()), gz(phi.size());
  geometry_.gradient().apply(phi, gx, gz);
  for (std::size_t i : interior_) {
    EXPECT_NEAR(gx[i], 2.0, 1e-12 * 3.0);
    EXPECT_NEAR(gz[i], -3.0, 1e-12 * 3.0);
  }
  // Linear exactness holds wherever L_i is invertible, boundary particles included.
  EXPECT_EQ(geometry_.fallback_counts().gradient, 0u);
  for (std::size_t i = 0; i < phi.size(); ++i) EXPECT_NEAR(gx[i], 2.0, 1e-10) << i;
}

TEST_F(Exactness, Sph2ReproducesQuadraticSecondDerivatives) {
  for (const Quadratic q :
       {Quadratic{0.3, -1.0, 2.0, 1.7, -0.6, 0.4}, Quadratic{-2.0, 0.5, 0.25, -3.0, 2.5, 5.0},
        Quadratic{1.0, 0.0, 0.0, 0.0, 1.0, 0.0}}) {
    const auto phi = sample(q);
    const std::size_t n = phi.size();
    std::vector<double> xx(n), zz(n), xz(n), g2x(n), g2z(n);
    geometry_.second_derivatives().apply(phi, xx, zz, xz);
    geometry_.second_derivatives().apply_gradient2(phi, g2x, g2z);
    const double scale = std::max({std::abs(2 * q.d), std::abs(2 * q.f), std::abs(q.e)});
    double worst = 0.0;
    for (std::size_t i : interior_) {
      worst = std::max(
          {worst, std::abs(xx[i] - 2 * q.d), std::abs(zz[i] - 2 * q.f), std::abs(xz[i] - q.e)});
      const double x = particles_.xi[i], z = particles_.zeta[i];
      const double gscale = std::hypot(q.dxi(x, z), q.dzeta(x, z)) + scale;
      EXPECT_NEAR(g2x[i], q.dxi(x, z), 1e-10 * gscale);
      EXPECT_NEAR(g2z[i], q.dzeta(x, z), 1e-10 * gscale);
    }
    EXPECT_LE(worst / scale, 1e-10);
  }
}

TEST_F(Exactness, StencilWeightsEqualDirectFormulas) {
  // The weights are the only code path of apply(); check them against eqs. (10)–(13) evaluated
  // directly (gradient first, then the bracket of eq. 12) on a non-polynomial field.
  const auto phi = sample([](double x, double z) { return std::sin(3 * x) * std::exp(z) + x * z; });
  const std::size_t n = phi.size();
  const auto& grad = geometry_.gradient();
  const auto& sph2 = geometry_.second_derivatives();
  std::vector<double> gx(n), gz(n), xx(n), zz(n), xz(n);
  grad.apply(phi, gx, gz);
  sph2.apply(phi, xx, zz, xz);
  const auto nb = nl_.neighbours();
  const auto dwx = nl_.dw_xi_ij(), dwz = nl_.dw_zeta_ij();
  double max_err = 0.0, max_val = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (sph2.fallback()[i]) continue;
    const Eigen::Matrix2d l = grad.correction()[i];
    Eigen::Vector2d direct_grad = Eigen::Vector2d::Zero();
    for (std::size_t k = nl_.begin(i); k < nl_.end(i); ++k)
      direct_grad +=
          particles_.volume[nb[k]] * (phi[nb[k]] - phi[i]) * (l * Eigen::Vector2d(dwx[k], dwz[k]));
    EXPECT_NEAR(direct_grad[0], gx[i], 1e-11 * (1 + direct_grad.norm()));
    EXPECT_NEAR(direct_grad[1], gz[i], 1e-11 * (1 + direct_grad.norm()));
    // Eq. (12) with M_i⁻¹ from the geometry; F uses the corrected gradient ∇̃w = L ∇w.
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (std::size_t k = nl_.begin(i); k < nl_.end(i); ++k) {
      const Eigen::Vector2d r(nl_.xi_ij(i, k), nl_.zeta_ij(i, k));
      const Eigen::Vector2d wt = l * Eigen::Vector2d(dwx[k], dwz[k]);
      const double f = r.dot(wt) / std::pow(r.squaredNorm(), 2);
      const Eigen::Vector3d q(r[0] * r[0], r[1] * r[1], r[0] * r[1]);
      rhs += particles_.volume[nb[k]] * f * q * (phi[nb[k]] - phi[i] - r.dot(direct_grad));
    }
    const Eigen::Vector3d d = 2.0 * sph2.inverse_moment()[i] * rhs;
    max_err = std::max(
        {max_err, std::abs(d[0] - xx[i]), std::abs(d[1] - zz[i]), std::abs(0.5 * d[2] - xz[i])});
    max_val = std::max({max_val, std::abs(d[0]), std::abs(d[1])});
  }
  EXPECT_LE(max_err, 1e-10 * max_val);
}

TEST_F(Exactness, CopiedGeometryStaysValid) {
  // Operators reference the neighbour list only, so a copy of the geometry is usable on its own.
  const Sph2Geometry copy = geometry_;
  const auto phi = sample(Quadratic{0.3, -1.0, 2.0, 1.7, -0.6, 0.4});
  std::vector<double> xx(phi.size()), zz(phi.size()), xz(phi.size());
  copy.second_derivatives().apply(phi, xx, zz, xz);
  for (std::size_t i : interior_) EXPECT_NEAR(xx[i], 3.4, 1e-10 * 3.4);
}

TEST_F(Exactness, QuinticSplineIsExactToo) {
  NeighbourList nl(Kernel::from_spacing(particles_.dx, KernelKind::quintic_spline));
  nl.build(particles_.xi, particles_.zeta);
  Sph2Geometry geometry;
  geometry.update(nl, particles_.volume);
  const Quadratic q{0.3, -1.0, 2.0, 1.7, -0.6, 0.4};
  const auto phi = sample(q);
  std::vector<double> xx(phi.size()), zz(phi.size()), xz(phi.size());
  geometry.second_derivatives().apply(phi, xx, zz, xz);
  for (std::size_t i : test::inside(particles_, 5.0 * particles_.dx, 1 - 5.0 * particles_.dx)) {
    EXPECT_NEAR(xx[i], 2 * q.d, 1e-10 * 3.4);
    EXPECT_NEAR(zz[i], 2 * q.f, 1e-10 * 3.4);
    EXPECT_NEAR(xz[i], q.e, 1e-10 * 3.4);
  }
}

}  // namespace
}  // namespace bfsph::operators
