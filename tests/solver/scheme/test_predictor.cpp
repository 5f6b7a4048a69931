// u* = uⁿ + θ_i Δt ν ∇²uⁿ, θ_i = min(1, 1/(Δt ν d_i)): explicit diffusion with a per-row
// stability limit (Asai et al. 2012 predictor; limit: forward Euler's positivity bound).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "operator_scene.hpp"
#include "operators/transformed_operators.hpp"
#include "scheme/predictor.hpp"

namespace bfsph::solver {
namespace {

struct Scene : test::OperatorScene {
  operators::TransformedOperators ops;
  std::vector<double> u, v, lap_u, lap_v, u_star, v_star;
  Scene() : OperatorScene(test::make_scheme_layout(0.01, 20, 12, 16)) {
    const std::vector<double> zero(s.size(), 0.0);
    ops.update(geometry, zero, zero);
    // A particle-scale checkerboard: the mode explicit diffusion amplifies first.
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double sign = std::cos(std::numbers::pi * std::round(s.xi[i] / s.dx - 0.5)) *
                          std::cos(std::numbers::pi * std::round(s.zeta[i] / s.dx - 0.5));
      u.push_back(s.kind[i] == 0 ? sign : 0.0);
      v.push_back(s.kind[i] == 0 ? 0.5 * sign : 0.0);
    }
    for (auto* f : {&lap_u, &lap_v, &u_star, &v_star}) f->assign(s.size(), 0.0);
  }
  std::size_t predict(double nu, double dt) {
    return predict_velocity(ops, {s.kind, u, v, nu, dt}, lap_u, lap_v, u_star, v_star);
  }
  double max_abs(const std::vector<double>& f) const {
    double m = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (s.kind[i] == 0) m = std::max(m, std::abs(f[i]));
    return m;
  }
};

TEST(Predictor, AStableStepIsThePlainExplicitDiffusion) {
  Scene sc;
  const double nu = 1e-6, dt = 1e-3;
  EXPECT_EQ(sc.predict(nu, dt), 0u);
  for (std::size_t i = 0; i < sc.s.size(); ++i) {
    if (sc.s.kind[i] != 0) continue;
    EXPECT_DOUBLE_EQ(sc.u_star[i], sc.u[i] + dt * nu * sc.lap_u[i]);
    EXPECT_DOUBLE_EQ(sc.v_star[i], sc.v[i] + dt * nu * sc.lap_v[i]);
  }
}

TEST(Predictor, ATooLongStepIsLimitedPerRowInsteadOfAmplifyingNoise) {
  Scene sc;
  // Δt ν = 20 dx²: forty to a hundred times the stable step on these rows.
  const double nu = 1.0, dt = 20 * sc.s.dx * sc.s.dx;
  const std::size_t limited = sc.predict(nu, dt);
  EXPECT_EQ(limited, sc.s.nx * sc.s.nz);
  // Unlimited, the same step would amplify the checkerboard many times over.
  std::vector<double> plain(sc.s.size());
  for (std::size_t i = 0; i < plain.size(); ++i) plain[i] = sc.u[i] + dt * nu * sc.lap_u[i];
  EXPECT_GT(sc.max_abs(plain), 20.0);
  EXPECT_LE(sc.max_abs(sc.u_star), 1.5);
  EXPECT_LE(sc.max_abs(sc.v_star), 0.75);
}

}  // namespace
}  // namespace bfsph::solver
