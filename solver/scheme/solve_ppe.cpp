#include "scheme/solve_ppe.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bfsph/error.hpp"

namespace bfsph::solver {

PpeSolver::PpeSolver(const PpeConfig& config)
    : amg_reuse_steps_(config.amg_reuse_steps),
      method_(config.solver),
      tolerance_(config.tolerance),
      max_iterations_(config.max_iterations) {
  if (method_ != "bicgstab_ilu0" && method_ != "bicgstab_amg" && method_ != "bicgstab_ilut" &&
      method_ != "bicgstab_diagonal" && method_ != "umfpack")
    throw InputError("ppe.solver = \"" + method_ + "\" is not a known solver");
  bicgstab_ilut_.setTolerance(tolerance_);
  bicgstab_ilut_.setMaxIterations(max_iterations_);
  bicgstab_ilu0_.setTolerance(tolerance_);
  bicgstab_ilu0_.setMaxIterations(max_iterations_);
  if (method_ == "bicgstab_amg") start_multigrid_runtime();
  bicgstab_amg_.setTolerance(tolerance_);
  bicgstab_amg_.setMaxIterations(max_iterations_);
  bicgstab_diagonal_.setTolerance(tolerance_);
  bicgstab_diagonal_.setMaxIterations(max_iterations_);
  bicgstab_ilut_.preconditioner().setDroptol(config.ilut_drop_tolerance);
  bicgstab_ilut_.preconditioner().setFillfactor(config.ilut_fill_factor);
}

template <class Solver>
PpeSolveStats PpeSolver::iterate(Solver& solver, const SparseMatrix& a, const Eigen::VectorXd& b,
                                 Eigen::VectorXd& x, bool factorise) {
  if (factorise) {
    solver.compute(a);
    if (solver.info() != Eigen::Success)
      throw RunError("PPE: the preconditioner could not be built (zero pivot)");
  }
  x = solver.solveWithGuess(b, x);
  PpeSolveStats stats{static_cast<int>(solver.iterations()), solver.error()};
  stats.converged = solver.info() == Eigen::Success || stats.residual <= tolerance_;
  return stats;
}

PpeSolveStats PpeSolver::solve(const SparseMatrix& a, const Eigen::VectorXd& b,
                               Eigen::VectorXd& x) {
  factorised_ = false;
  return run(a, b, x, true);
}

PpeSolveStats PpeSolver::solve_again(const SparseMatrix& a, const Eigen::VectorXd& b,
                                     Eigen::VectorXd& x) {
  return run(a, b, x, !factorised_);
}

PpeSolveStats PpeSolver::solve_amg(const SparseMatrix& a, const Eigen::VectorXd& b,
                                   Eigen::VectorXd& x, bool factorise) {
  // A hierarchy is dearer to build than to apply (at 1.4·10⁵ rows about as much as the whole
  // solve), and the PPE of the next steps differs little: an older one may serve again, until
  // the iterations it needs show that the matrix has moved on.
  const bool keep = factorise && amg_age_ > 0 && amg_age_ < amg_reuse_steps_ &&
                    bicgstab_amg_.preconditioner().rows() == a.rows();
  if (keep) {
    const int allowed = std::min(2 * amg_iterations_ + 2, max_iterations_);
    bicgstab_amg_.preconditioner().keep_hierarchy(true);
    bicgstab_amg_.setMaxIterations(allowed);
    amg_start_ = x;
    auto stats = iterate(bicgstab_amg_, a, b, x, true);
    bicgstab_amg_.preconditioner().keep_hierarchy(false);
    bicgstab_amg_.setMaxIterations(max_iterations_);
    if (stats.converged && stats.iterations <= allowed) {
      ++amg_age_;
      return stats;
    }
    x = amg_start_;  // the old hierarchy no longer fits: start over with a new one
  }
  auto stats = iterate(bicgstab_amg_, a, b, x, factorise);
  if (factorise) {
    amg_age_ = 1;
    amg_iterations_ = stats.iterations;
  }
  return stats;
}

PpeSolveStats PpeSolver::run(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                             bool factorise) {
  PpeSolveStats stats;
  const double bnorm = b.norm();
  if (bnorm == 0) {
    x.setZero();
    return stats;
  }
  if (method_ == "umfpack") {
    if (factorise) {
      column_major_ = a;
      umfpack_.compute(column_major_);
      if (umfpack_.info() != Eigen::Success)
        throw RunError("PPE: UMFPACK could not factorise the pressure matrix (singular?)");
    }
    x = umfpack_.solve(b);
    stats.iterations = 1;
    stats.residual = (a * x - b).norm() / bnorm;
  } else if (method_ == "bicgstab_ilu0") {
    stats = iterate(bicgstab_ilu0_, a, b, x, factorise);
  } else if (method_ == "bicgstab_amg") {
    stats = solve_amg(a, b, x, factorise);
  } else if (method_ == "bicgstab_ilut") {
    stats = iterate(bicgstab_ilut_, a, b, x, factorise);
  } else {
    stats = iterate(bicgstab_diagonal_, a, b, x, factorise);
  }
  factorised_ = true;
  if (!stats.converged || !std::isfinite(stats.residual) ||
      stats.residual > std::max(tolerance_, 1e-10) * 10) {
    std::ostringstream os;
    os << "PPE did not converge: " << method_ << " stopped after " << stats.iterations
       << " iterations at relative residual " << stats.residual
       << " (ppe.tolerance = " << tolerance_ << ", ppe.max_iterations = " << max_iterations_ << ")";
    throw RunError(os.str());
  }
  return stats;
}

}  // namespace bfsph::solver
