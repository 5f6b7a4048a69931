// A pⁿ⁺¹ = b for the non-symmetric PPE: BiCGSTAB with an incomplete LU (ILU(0), threshold ILUT),
// multigrid (BoomerAMG) or diagonal preconditioner, warm-started; or a direct sparse LU (UMFPACK).
#pragma once

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/UmfPackSupport>
#include <string>

#include "bfsph/case_config.hpp"
#include "scheme/assemble_ppe.hpp"
#include "scheme/boomeramg_preconditioner.hpp"
#include "scheme/ilu0_preconditioner.hpp"

namespace bfsph::solver {

struct PpeSolveStats {
  int iterations = 0;
  double residual = 0;  // ‖A p − b‖ / ‖b‖
  bool converged = true;
};

class PpeSolver {
 public:
  explicit PpeSolver(const PpeConfig& config);
  // x holds the warm start on entry and the solution on exit. Throws RunError on failure.
  PpeSolveStats solve(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x);
  // The same matrix `a` as the last solve(), another right-hand side: reuses its preconditioner or
  // factorisation (built here if that solve had nothing to do).
  PpeSolveStats solve_again(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x);
  const std::string& method() const { return method_; }
  // The next solve() builds its preconditioner afresh (bicgstab_amg with ppe.amg_reuse_steps > 1
  // may otherwise keep an older one): after the particles were reordered, the old rows are wrong.
  void rebuild_preconditioner() { amg_age_ = 0; }
  // The next solve() starts from nothing kept, as a new solver's first solve does: a run restarted
  // from the state before it takes the same path as one that went on.
  bool builds_next() const {
    return method_ != "bicgstab_amg" || amg_age_ == 0 || amg_age_ >= amg_reuse_steps_;
  }
  // Some solves keep what an earlier one built: not every step is a restart point.
  bool keeps_between_steps() const { return method_ == "bicgstab_amg" && amg_reuse_steps_ > 1; }

 private:
  template <class Solver>
  PpeSolveStats iterate(Solver& solver, const SparseMatrix& a, const Eigen::VectorXd& b,
                        Eigen::VectorXd& x, bool factorise);
  PpeSolveStats run(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                    bool factorise);
  bool factorised_ = false;  // the last solve() built a preconditioner/factorisation
  PpeSolveStats solve_amg(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                          bool factorise);
  int amg_reuse_steps_ = 1;
  int amg_age_ = 0;         // solves the current hierarchy has served; 0: build one
  int amg_iterations_ = 0;  // iterations of the first solve with it
  Eigen::VectorXd amg_start_;

  std::string method_;
  double tolerance_;
  int max_iterations_;
  Eigen::BiCGSTAB<SparseMatrix, Eigen::IncompleteLUT<double, int>> bicgstab_ilut_;
  Eigen::BiCGSTAB<SparseMatrix, Eigen::DiagonalPreconditioner<double>> bicgstab_diagonal_;
  Eigen::BiCGSTAB<SparseMatrix, Ilu0Preconditioner> bicgstab_ilu0_;
  Eigen::BiCGSTAB<SparseMatrix, BoomerAmgPreconditioner> bicgstab_amg_;
  Eigen::UmfPackLU<Eigen::SparseMatrix<double, Eigen::ColMajor, int>> umfpack_;
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> column_major_;
};

}  // namespace bfsph::solver
