// M = L U with the sparsity pattern of A (ILU(0), Saad, Iterative Methods for Sparse Linear
// Systems, 2nd ed., Alg. 10.4): the PPE preconditioner whose build costs one pass over the rows.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "scheme/eigen_preconditioner.hpp"

namespace bfsph::solver {

// An Eigen preconditioner (analyzePattern/factorize/compute/solve) for a row-major matrix with
// sorted column indices and a stored diagonal in every row, as assemble_ppe writes it. Unlike
// Eigen's IncompleteLUT it allocates only on growth and never sorts, so a fresh factorisation
// every step costs about two matrix-vector products; the particle order (columns of the lattice)
// keeps the strongest (vertical) couplings inside the factors. The factors have A's pattern, so
// they read A's index arrays rather than copying them: A must stay unchanged while this
// preconditioner is used (as the iterative solver it serves requires anyway).
class Ilu0Preconditioner : public EigenPreconditioner<Ilu0Preconditioner> {
 public:
  Ilu0Preconditioner() = default;

  Eigen::Index rows() const { return static_cast<Eigen::Index>(diagonal_.size()); }

  template <class MatrixType>
  Ilu0Preconditioner& factorize(const MatrixType& a) {
    return factorize(static_cast<std::size_t>(a.rows()), a.outerIndexPtr(), a.innerIndexPtr(),
                     a.valuePtr(), static_cast<std::size_t>(a.nonZeros()));
  }

  template <typename Rhs, typename Dest>
  void _solve_impl(const Rhs& b, Dest& x) const {
    x = b;
    apply(x.data());
  }

 private:
  Ilu0Preconditioner& factorize(std::size_t n, const int* outer, const int* inner,
                                const double* values, std::size_t nnz);
  // x ← U⁻¹ L⁻¹ x in place (L unit lower triangular).
  void apply(double* x) const;

  const int* outer_ = nullptr;  // A's
  const int* inner_ = nullptr;
  std::vector<double> values_;
  std::vector<int> diagonal_;  // position of a_ii in values_
  std::vector<int> position_;  // scratch: where column j sits in the current row, or -1
};

}  // namespace bfsph::solver
