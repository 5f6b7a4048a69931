#include "scheme/closed_domain_ppe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bfsph/error.hpp"

namespace bfsph::solver {

namespace {

// The fluid particle nearest the fluid's centroid: far from every wall, where a row has the
// full, symmetric stencil. Which one does not matter for the result (its row holds as well).
std::size_t central_fluid_particle(const ClosedPpeInputs& in) {
  double sx = 0, sz = 0, count = 0;
  for (std::size_t i = 0; i < in.kind.size(); ++i)
    if (in.kind[i] == 0) {
      sx += in.xi[i];
      sz += in.zeta[i];
      count += 1;
    }
  if (count == 0) throw RunError("closed-domain PPE: no fluid particle");
  sx /= count;
  sz /= count;
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < in.kind.size(); ++i) {
    if (in.kind[i] != 0) continue;
    const double d2 = (in.xi[i] - sx) * (in.xi[i] - sx) + (in.zeta[i] - sz) * (in.zeta[i] - sz);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

}  // namespace

ClosedPpeResult ClosedDomainPpe::solve(PpeSolver& solver, const operators::NeighbourList& nl,
                                       std::span<const double> laplacian_ij,
                                       const ClosedPpeInputs& in, SparseMatrix& a,
                                       const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
                                       bool uniform_source) {
  const auto n = static_cast<Eigen::Index>(nl.particle_count());
  ClosedPpeResult r;
  r.pinned = central_fluid_particle(in);
  const auto k = static_cast<Eigen::Index>(r.pinned);

  // e in the assembled (unit-diagonal) rows: a fluid row was divided by its diagonal −Σ_j L_ij.
  e_.setZero(n);
  for (std::size_t i = 0; i < nl.particle_count(); ++i) {
    if (in.kind[i] != 0) continue;
    double diagonal = 0;
    for (std::size_t p = nl.begin(i); p < nl.end(i); ++p) diagonal -= laplacian_ij[p];
    if (diagonal != 0) e_[static_cast<Eigen::Index>(i)] = 1 / diagonal;
  }

  // Pin row k (q_k = 0) for the two solves, keeping its coefficients to test the row afterwards.
  const int begin = a.outerIndexPtr()[k], end = a.outerIndexPtr()[k + 1];
  saved_row_.assign(a.valuePtr() + begin, a.valuePtr() + end);
  for (int p = begin; p < end; ++p) a.valuePtr()[p] = a.innerIndexPtr()[p] == k ? 1.0 : 0.0;
  b_ = rhs;
  b_[k] = 0;
  const double e_k = e_[k];
  e_[k] = 0;
  // Warm starts: the last step's pair, or the given q (shifted to q_k = 0) on the first step.
  if (q1_.size() != n) {
    q1_ = x.size() == n ? Eigen::VectorXd(x.array() - x[k]) : Eigen::VectorXd::Zero(n);
    q2_.setZero(n);
  }
  try {
    const auto s1 = solver.solve(a, b_, q1_);
    PpeSolveStats s2;
    if (uniform_source) s2 = solver.solve_again(a, e_, q2_);
    r.stats = {s1.iterations + s2.iterations, std::max(s1.residual, s2.residual),
               s1.converged && s2.converged};
  } catch (...) {
    std::copy(saved_row_.begin(), saved_row_.end(), a.valuePtr() + begin);
    throw;
  }
  std::copy(saved_row_.begin(), saved_row_.end(), a.valuePtr() + begin);

  // Row k of the original system: A_k (q1 − λ q2) + λ e_k = b_k.
  double r1 = -rhs[k], r2 = -e_k;
  for (int p = begin; p < end; ++p) {
    const auto col = a.innerIndexPtr()[p];
    r1 += saved_row_[static_cast<std::size_t>(p - begin)] * q1_[col];
    r2 += saved_row_[static_cast<std::size_t>(p - begin)] * q2_[col];
  }
  double lambda = 0;
  if (uniform_source) {
    if (!(std::abs(r2) > 0))
      throw RunError("closed-domain PPE: the uniform source does not reach the pinned row");
    lambda = r1 / r2;
  }
  x = q1_ - lambda * q2_;
  r.source = lambda;
  double bmax = rhs.cwiseAbs().maxCoeff();
  r.pinned_error = std::abs(r1 - lambda * r2) / (bmax > 0 ? bmax : 1.0);

  // Reference level: the mean fluid p is zero. Only the rows coupled to the fluid shift; a wall
  // row with no fluid neighbour is its own equation q = 0.
  double sum = 0, vol = 0;
  for (std::size_t i = 0; i < nl.particle_count(); ++i)
    if (in.kind[i] == 0) {
      sum += in.volume[i] * (x[static_cast<Eigen::Index>(i)] - in.rho_g_y[i]);
      vol += in.volume[i];
    }
  const double mean = vol > 0 ? sum / vol : 0;
  for (std::size_t i = 0; i < nl.particle_count(); ++i)
    if (in.kind[i] == 0 || in.has_fluid[i]) x[static_cast<Eigen::Index>(i)] -= mean;
  return r;
}

}  // namespace bfsph::solver
