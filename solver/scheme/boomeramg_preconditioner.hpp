// M⁻¹ b = one algebraic-multigrid V-cycle on A (hypre BoomerAMG; Henson & Yang, Appl. Numer.
// Math. 41, 2002): the PPE preconditioner whose iteration count does not grow with the particles.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "scheme/eigen_preconditioner.hpp"

namespace bfsph::solver {

// Starts MPI (a singleton rank unless launched by mpirun) and hypre, once per process, and
// registers their shutdown at exit. MPI_Init forks a helper, which leaves every page the process
// has written copy-on-write until it is written again: called before the particle and pair
// arrays exist, that costs nothing; on the first solve it cost one page fault per page of them
// (at 10⁶ particles about a second, which the first measurements charged to the step).
void start_multigrid_runtime();

// An Eigen preconditioner (compute/solve) that hands a row-major matrix to hypre's ParCSR format
// on one MPI rank and applies a single BoomerAMG V-cycle per solve(). ILU(0)'s iterations grow
// with the particle count (16 at 2·10⁴ particles, 74 at 10⁶ in `make bench`) because it only
// smooths the error locally; the V-cycle removes the smooth error on coarse levels too.
// Settings, chosen on PPE matrices of CADAM at dx = 0.01 (1.4·10⁵ rows; docs/decisions.md):
// HMIS coarsening with extended+i interpolation (at most 4 entries per row) keeps the coarse
// operators about as sparse as the 30-neighbour fine one, one level of aggressive coarsening
// halves the set-up for a few more iterations, and forward hybrid Gauss–Seidel smoothing needs
// fewer iterations than the symmetric or l1 variants on these non-symmetric rows. MPI is started
// by start_multigrid_runtime() (PpeSolver calls it when built) or else on the first compute().
class BoomerAmgPreconditioner : public EigenPreconditioner<BoomerAmgPreconditioner> {
 public:
  BoomerAmgPreconditioner() = default;
  ~BoomerAmgPreconditioner();
  BoomerAmgPreconditioner(const BoomerAmgPreconditioner&) = delete;
  BoomerAmgPreconditioner& operator=(const BoomerAmgPreconditioner&) = delete;

  Eigen::Index rows() const { return static_cast<Eigen::Index>(n_); }

  template <class MatrixType>
  BoomerAmgPreconditioner& factorize(const MatrixType& a) {
    static_assert(MatrixType::IsRowMajor, "BoomerAmgPreconditioner reads rows");
    if (keep_ && amg_ && a.rows() == n_) return *this;
    return setup(static_cast<int>(a.rows()), a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr());
  }

  template <typename Rhs, typename Dest>
  void _solve_impl(const Rhs& b, Dest& x) const {
    x.resize(b.rows());
    apply(b.data(), x.data());  // Eigen's Krylov solvers hand over plain vectors
  }

  // While set, compute() keeps the last hierarchy (built from an earlier, similar matrix) as the
  // preconditioner of the new one instead of rebuilding it.
  void keep_hierarchy(bool keep) { keep_ = keep; }
  // Levels of the last hierarchy built (1: the matrix was too small to coarsen).
  int levels() const;

 private:
  BoomerAmgPreconditioner& setup(int n, const int* outer, const int* inner, const double* values);
  void apply(const double* b, double* x) const;
  void release_hierarchy();  // the matrix copy and the levels
  void release();            // and the work vectors

  int n_ = 0;
  // hypre handles (opaque pointers), kept as void* so this header does not pull in MPI.
  void* matrix_ = nullptr;  // HYPRE_IJMatrix
  void* rhs_ = nullptr;     // HYPRE_IJVector
  void* solution_ = nullptr;
  void* amg_ = nullptr;  // HYPRE_Solver
  std::vector<int> row_sizes_, row_index_;
  bool keep_ = false;
};

}  // namespace bfsph::solver
