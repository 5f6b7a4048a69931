// The PPE of a closed domain (no free-surface row): every fluid row annihilates constants and so
// does every wall row (a Shepard average), so A has the constants as its null space and A q = b is
// solvable only if b is compatible — which the discrete source (ρ/Δt ∇·u*, the density term) never
// is exactly. Fixing one particle's q alone (a Dirichlet row) would make A invertible but leave
// that particle's own equation unsatisfied: the whole incompatibility then sits on it as a point
// source, a local pressure spike. Instead the system is solved with one unknown more, a uniform
// source λ added to every fluid row (the discrete mean of the divergence, removed as for any
// all-Neumann Poisson problem):
//   A q + λ e = b,  e_i = 1 on every fluid row (in the unscaled ∇²q units), 0 on wall rows,
// and the reference level: the volume-weighted mean of p = q − ρ g y over the fluid is 0.
// It costs two solves with one matrix and one preconditioner: with particle k's row pinned (B),
// B q1 = b, B q2 = e, then q = q1 − λ q2 with λ chosen so that row k holds too.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "operators/neighbour_list.hpp"
#include "scheme/assemble_ppe.hpp"
#include "scheme/solve_ppe.hpp"

namespace bfsph::solver {

struct ClosedPpeInputs {
  std::span<const std::int32_t> kind;
  std::span<const std::uint8_t> has_fluid;  // wall rows coupled to the fluid (WallExtrapolation)
  std::span<const double> volume;
  std::span<const double> xi, zeta;
  std::span<const double> rho_g_y;  // ρ g y: q − p, for the reference level of p
};

struct ClosedPpeResult {
  PpeSolveStats stats;      // iterations of both solves, the larger residual
  double source = 0;        // λ of A q + λ e = b, in unscaled fluid-row units (Pa/m²)
  std::size_t pinned = 0;   // the particle whose row was pinned for the two solves
  double pinned_error = 0;  // |A_k q + λ e_k − b_k| / max|b|: that row's equation holds too
};

class ClosedDomainPpe {
 public:
  // `a`, `rhs` as assembled (unit-diagonal rows); `a` is restored on return. `x`: warm start
  // (q) on entry, solution on exit. With uniform_source = false, λ = 0: the plain pinned solve,
  // kept to measure what the uniform source buys.
  ClosedPpeResult solve(PpeSolver& solver, const operators::NeighbourList& nl,
                        std::span<const double> laplacian_ij, const ClosedPpeInputs& in,
                        SparseMatrix& a, const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
                        bool uniform_source = true);

 private:
  Eigen::VectorXd b_, e_, q1_, q2_;
  std::vector<double> saved_row_;
};

}  // namespace bfsph::solver
