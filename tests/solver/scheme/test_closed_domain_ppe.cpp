// The PPE of a closed box (bed, side walls and a lid; no free-surface row) is singular: its
// rows annihilate constants. ClosedDomainPpe must recover a manufactured pressure up to that
// constant, find the uniform source that makes an incompatible right-hand side solvable, satisfy
// every row — the pinned one too — and fix the level by the mean fluid pressure.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include "operators/neighbour_list.hpp"
#include "operators/sph2_geometry.hpp"
#include "operators/transformed_operators.hpp"
#include "scheme/assemble_ppe.hpp"
#include "scheme/closed_domain_ppe.hpp"
#include "scheme/wall_boundary.hpp"
#include "scheme_layout.hpp"

namespace bfsph::solver {
namespace {

// A unit box of 16 × 16 fluid particles, jittered so no row is symmetric, with a 3-layer lid.
struct ClosedBox {
  test::SchemeLayout s;
  operators::NeighbourList nl;
  operators::Sph2Geometry geometry;
  operators::TransformedOperators ops;
  WallExtrapolation walls;
  std::vector<std::int32_t> surface;
  std::vector<double> zeros, ones, rho_g_y, flat;
  SparseMatrix a;
  Eigen::VectorXd rhs;

  explicit ClosedBox(const std::vector<double>& divergence_of_xy, double rho_g = 0)
      : s(test::make_scheme_layout(1.0 / 16, 16, 16, 16)),
        nl(operators::Kernel::from_spacing(1.0 / 16)) {
    const double dx = s.dx;
    for (long a = -s.layers; a < static_cast<long>(s.nx) + s.layers; ++a)
      for (int k = 0; k < s.layers; ++k) {
        const bool inside = a >= 0 && a < static_cast<long>(s.nx);
        s.xi.push_back((static_cast<double>(a) + 0.5) * dx);
        s.zeta.push_back(s.depth + (k + 0.5) * dx);
        s.volume.push_back(dx * dx);
        s.kind.push_back(inside && k == 0 ? 1 : 2);
      }
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == 0) {
        s.xi[i] += 0.15 * dx * std::sin(37.0 * static_cast<double>(i));
        s.zeta[i] += 0.15 * dx * std::cos(53.0 * static_cast<double>(i));
      }
    const auto n = s.size();
    nl.build(s.xi, s.zeta);
    geometry.update(nl, s.volume);
    flat.assign(n, 0.0);
    ops.update(geometry, flat, flat);
    wall_extrapolation(nl, s.kind, walls);
    surface.assign(n, 0);
    zeros.assign(n, 0.0);
    ones.assign(n, 1.0);
    rho_g_y.resize(n);
    for (std::size_t i = 0; i < n; ++i) rho_g_y[i] = rho_g * s.zeta[i];
    // rhs = (ρ/Δt) ∇·u* with ρ = Δt = 1: the given divergence.
    std::vector<double> divergence(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      divergence[i] = divergence_of_xy.empty() ? 0 : divergence_of_xy[i];
    const PpeInputs in{s.kind, surface, zeros, divergence, ones, ones, 1.0, 0.0, 1.0};
    assemble_ppe(nl, ops.laplacian_ij(), walls, in, a, rhs);
  }

  ClosedPpeInputs inputs() const {
    return {s.kind, walls.has_fluid, s.volume, s.xi, s.zeta, rho_g_y};
  }
  // Scaled uniform source: 1 in every unscaled fluid row.
  Eigen::VectorXd uniform() const {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(s.size()));
    const auto lap = ops.laplacian_ij();
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] != 0) continue;
      double d = 0;
      for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) d -= lap[k];
      e[static_cast<Eigen::Index>(i)] = 1 / d;
    }
    return e;
  }
  double fluid_mean(const Eigen::VectorXd& q) const {
    double sum = 0, vol = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == 0)
        sum += s.volume[i] * (q[static_cast<Eigen::Index>(i)] - rho_g_y[i]), vol += s.volume[i];
    return sum / vol;
  }
};

PpeConfig config(const std::string& solver) {
  PpeConfig c;
  c.solver = solver;
  c.tolerance = 1e-12;
  c.max_iterations = 2000;
  return c;
}

// q on the fluid, Shepard-extrapolated onto the coupled walls: then every wall row of A q is 0.
Eigen::VectorXd manufactured(const ClosedBox& b) {
  const auto n = static_cast<Eigen::Index>(b.s.size());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < b.s.size(); ++i)
    if (b.s.kind[i] == 0)
      q[static_cast<Eigen::Index>(i)] =
          50 + std::cos(std::numbers::pi * b.s.xi[i]) * std::cos(std::numbers::pi * b.s.zeta[i]);
  const auto nb = b.nl.neighbours();
  for (std::size_t i = 0; i < b.s.size(); ++i) {
    if (b.s.kind[i] == 0 || !b.walls.has_fluid[i]) continue;
    double v = 0;
    for (std::size_t k = b.nl.begin(i); k < b.nl.end(i); ++k)
      v += b.walls.weight_ij(i, k) * q[nb[k]];
    q[static_cast<Eigen::Index>(i)] = v;
  }
  return q;
}

class ClosedDomain : public ::testing::TestWithParam<std::string> {};

TEST_P(ClosedDomain, RecoversAManufacturedPressureUpToItsMean) {
  ClosedBox b({});
  const Eigen::VectorXd exact = manufactured(b);
  const Eigen::VectorXd rhs = b.a * exact;  // compatible by construction
  ASSERT_GT(rhs.norm(), 1e-3);
  PpeSolver solver(config(GetParam()));
  ClosedDomainPpe closed;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(rhs.size());
  const auto r = closed.solve(solver, b.nl, b.ops.laplacian_ij(), b.inputs(), b.a, rhs, q);
  const double shift = b.fluid_mean(exact);
  double worst = 0;
  for (std::size_t i = 0; i < b.s.size(); ++i)
    if (b.s.kind[i] == 0)
      worst = std::max(worst, std::abs(q[static_cast<Eigen::Index>(i)] -
                                       (exact[static_cast<Eigen::Index>(i)] - shift)));
  EXPECT_LT(worst, 1e-7);
  EXPECT_NEAR(b.fluid_mean(q), 0.0, 1e-10);
  // The source a compatible right-hand side needs is zero (rows are ~1e2·λ in scaled units).
  EXPECT_LT(std::abs(r.source), 1e-6);
  EXPECT_LT(r.pinned_error, 1e-8);
}

TEST_P(ClosedDomain, FindsTheUniformSourceOfAnIncompatibleRightHandSide) {
  ClosedBox b({});
  const Eigen::VectorXd exact = manufactured(b);
  const double source = 3.5;
  const Eigen::VectorXd rhs = b.a * exact + source * b.uniform();
  PpeSolver solver(config(GetParam()));
  ClosedDomainPpe closed;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(rhs.size());
  const auto r = closed.solve(solver, b.nl, b.ops.laplacian_ij(), b.inputs(), b.a, rhs, q);
  EXPECT_NEAR(r.source, source, 1e-6 * source);
  const double shift = b.fluid_mean(exact);
  for (std::size_t i = 0; i < b.s.size(); ++i) {
    if (b.s.kind[i] != 0) continue;
    const auto r_i = static_cast<Eigen::Index>(i);
    ASSERT_NEAR(q[r_i], exact[r_i] - shift, 1e-7) << i;
  }
  // Every row holds, the pinned one included: A q + λ e = b.
  const Eigen::VectorXd residual = b.a * q + r.source * b.uniform() - rhs;
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-8 * rhs.cwiseAbs().maxCoeff());
}

TEST_P(ClosedDomain, PlainPinningPutsTheIncompatibilityOnOneParticle) {
  // What the uniform source buys: a divergence with a nonzero mean (as the one-sided density
  // relaxation always has) solved by pinning alone leaves the pinned row violated by the whole
  // mismatch, a point source in q; with the source, the pinned row holds like every other.
  const ClosedBox probe({});
  std::vector<double> divergence(probe.s.size(), 0.0);
  for (std::size_t i = 0; i < probe.s.size(); ++i)
    if (probe.s.kind[i] == 0) divergence[i] = 1 + 0.5 * std::sin(5 * probe.s.xi[i]);
  ClosedBox b(divergence);
  PpeSolver solver(config(GetParam()));
  ClosedDomainPpe with, without;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(b.rhs.size()), q_pinned = q;
  const auto r = with.solve(solver, b.nl, b.ops.laplacian_ij(), b.inputs(), b.a, b.rhs, q);
  const auto r0 =
      without.solve(solver, b.nl, b.ops.laplacian_ij(), b.inputs(), b.a, b.rhs, q_pinned, false);
  EXPECT_EQ(r.pinned, r0.pinned);
  EXPECT_LT(r.pinned_error, 1e-8);
  EXPECT_GT(r0.pinned_error, 1.0);  // a whole right-hand side's worth on one row
  // The difference is a discrete point source at the pinned particle: largest there.
  double range = 0, worst = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < b.s.size(); ++i) {
    if (b.s.kind[i] != 0) continue;
    const auto r_i = static_cast<Eigen::Index>(i);
    range = std::max(range, std::abs(q[r_i]));
    const double d = std::abs(q_pinned[r_i] - q[r_i]);
    if (d > worst) worst = d, at = i;
  }
  EXPECT_EQ(at, r.pinned);
  std::cout << "pinned-only: row error " << r0.pinned_error << " of max|b|, largest q change "
            << worst / range << " of max|q| at the pinned particle; with the source: row error "
            << r.pinned_error << ", lambda " << r.source << "\n";
  // The divergence's mean is what the source removes: λ ≈ its volume mean (1 + small terms).
  EXPECT_GT(r.source, 0.8);
  EXPECT_LT(r.source, 1.2);
}

TEST_P(ClosedDomain, HydrostaticBoxUnderGravityHasUniformPiezometricPressure) {
  // q = p + ρ g y: at rest the source is zero and q is uniform, so p = ρ g (ȳ − y) exactly.
  const double rho_g = 9810;
  ClosedBox b({}, rho_g);
  PpeSolver solver(config(GetParam()));
  ClosedDomainPpe closed;
  Eigen::VectorXd q = Eigen::VectorXd::Constant(b.rhs.size(), 123.0);
  closed.solve(solver, b.nl, b.ops.laplacian_ij(), b.inputs(), b.a, b.rhs, q);
  double mean_y = 0, vol = 0;
  for (std::size_t i = 0; i < b.s.size(); ++i)
    if (b.s.kind[i] == 0) mean_y += b.s.volume[i] * b.s.zeta[i], vol += b.s.volume[i];
  mean_y /= vol;
  for (std::size_t i = 0; i < b.s.size(); ++i)
    if (b.s.kind[i] == 0) {
      const double p = q[static_cast<Eigen::Index>(i)] - b.rho_g_y[i];
      ASSERT_NEAR(p, rho_g * (mean_y - b.s.zeta[i]), 1e-9 * rho_g) << i;
    }
}

INSTANTIATE_TEST_SUITE_P(Solvers, ClosedDomain, ::testing::Values("bicgstab_ilut", "umfpack"));

}  // namespace
}  // namespace bfsph::solver
