// The interface Eigen's iterative solvers (BiCGSTAB here) expect of a preconditioner M ≈ A:
// compute(A) builds M, solve(b) returns M⁻¹ b; Guennebaud, Jacob et al., Eigen 3.4.
#pragma once

#include <Eigen/Core>

namespace bfsph::solver {

// CRTP base: Derived provides rows(), factorize(A) (returning Derived&) and
// _solve_impl(b, x) (x = M⁻¹ b); this supplies the rest of what Eigen calls.
template <class Derived>
class EigenPreconditioner {
 public:
  using Scalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };

  Eigen::Index cols() const { return derived().rows(); }

  template <class MatrixType>
  Derived& analyzePattern(const MatrixType&) {
    return derived();
  }
  // Templates, so that the Ref<const Matrix> an Eigen solver hands over is read in place: a
  // conversion to a Matrix would be a temporary copy whose index arrays die on return.
  template <class MatrixType>
  Derived& compute(const MatrixType& a) {
    return derived().factorize(a);
  }

  template <typename Rhs>
  Eigen::Solve<Derived, Rhs> solve(const Eigen::MatrixBase<Rhs>& b) const {
    return Eigen::Solve<Derived, Rhs>(derived(), b.derived());
  }

  Eigen::ComputationInfo info() const { return info_; }

 protected:
  Eigen::ComputationInfo info_ = Eigen::Success;

 private:
  Derived& derived() { return static_cast<Derived&>(*this); }
  const Derived& derived() const { return static_cast<const Derived&>(*this); }
};

}  // namespace bfsph::solver
