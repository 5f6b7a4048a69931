// D̃ = −Gᵀ in ⟨f, g⟩ = Σ V f g, with G the transformed corrected gradient (Bonet & Lok 1999):
// checked as an identity on a jittered cloud over a curved bed, and as a divergence inside it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bed_scene.hpp"
#include "operators/adjoint_divergence.hpp"

namespace bfsph::operators {
namespace {

struct Cloud : BedScene {
  std::vector<std::int32_t> kind;

  explicit Cloud(double jitter) : BedScene(30, jitter, FirstDerivative::corrected_gradient) {
    // The two bottom rows play the wall: they carry pressure but no corrected velocity.
    for (double z : particles.zeta) kind.push_back(z < 2 * particles.dx ? 1 : 0);
  }
  std::vector<double> div(const std::vector<double>& u, const std::vector<double>& v) const {
    std::vector<double> d(u.size());
    adjoint_divergence(ops, geometry.gradient().correction(), dh, particles.volume, kind, u, v, d);
    return d;
  }
};

TEST(AdjointDivergence, IsTheNegativeAdjointOfTheCorrectedGradient) {
  const Cloud c(0.3);
  const std::size_t n = c.particles.size();
  std::vector<double> q(n), u(n), v(n), gx(n), gy(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = c.particles.xi[i], z = c.particles.zeta[i];
    q[i] = std::sin(3 * x + 1) * std::cos(2 * z) + 0.1 * std::sin(40.0 * static_cast<double>(i));
    u[i] = std::cos(5 * x * z) + 0.2 * std::cos(17.0 * static_cast<double>(i));
    v[i] = x * x - z;
  }
  c.ops.gradient(q, gx, gy);
  const auto d = c.div(u, v);
  double lhs = 0, rhs = 0, scale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double vol = c.particles.volume[i];
    if (c.kind[i] == 0) lhs += vol * (u[i] * gx[i] + v[i] * gy[i]);
    rhs -= vol * q[i] * d[i];
    scale += vol * std::abs(u[i] * gx[i] + v[i] * gy[i]);
  }
  EXPECT_NEAR(lhs, rhs, 1e-12 * scale);
  EXPECT_GT(scale, 1.0);  // the identity is not 0 = 0
}

TEST(AdjointDivergence, ReadsTheDivergenceOfALinearFieldInsideTheCloud) {
  const Cloud c(0.0);
  const std::size_t n = c.particles.size();
  std::vector<double> u(n), v(n);
  // u = (x, −y/2) in physical coordinates (y = ζ + h): ∇·u = 1/2 everywhere.
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = c.particles.xi[i];
    v[i] = -0.5 * c.particles.zeta[i];
  }
  const auto d = c.div(u, v);
  const auto inner = test::inside(c.particles, 0.3, 0.7);
  ASSERT_GT(inner.size(), 100u);
  for (std::size_t i : inner) EXPECT_NEAR(d[i], 0.5, 0.05) << "particle " << i;
}

}  // namespace
}  // namespace bfsph::operators
