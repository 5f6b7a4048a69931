#include "scheme/ilu0_preconditioner.hpp"

#include <cmath>

namespace bfsph::solver {

Ilu0Preconditioner& Ilu0Preconditioner::factorize(std::size_t n, const int* outer, const int* inner,
                                                  const double* values, std::size_t nnz) {
  outer_ = outer;
  inner_ = inner;
  values_.assign(values, values + nnz);
  diagonal_.assign(n, -1);
  position_.assign(n, -1);
  info_ = Eigen::Success;
  for (std::size_t i = 0; i < n; ++i) {
    const int begin = outer_[i], end = outer_[i + 1];
    for (int k = begin; k < end; ++k) position_[static_cast<std::size_t>(inner_[k])] = k;
    for (int k = begin; k < end; ++k) {
      const auto j = static_cast<std::size_t>(inner_[k]);
      if (j >= i) {
        if (j == i) diagonal_[i] = k;
        break;
      }
      // Row j is final: l_ij = a_ij / u_jj, then subtract l_ij times its upper part where the
      // pattern of row i has room (fill-in outside the pattern is dropped).
      const double l_ij = values_[k] / values_[static_cast<std::size_t>(diagonal_[j])];
      values_[k] = l_ij;
      for (int m = diagonal_[j] + 1; m < outer_[j + 1]; ++m) {
        const int p = position_[static_cast<std::size_t>(inner_[m])];
        if (p >= 0) values_[p] -= l_ij * values_[m];
      }
    }
    for (int k = begin; k < end; ++k) position_[static_cast<std::size_t>(inner_[k])] = -1;
    if (diagonal_[i] < 0 || values_[diagonal_[i]] == 0 || !std::isfinite(values_[diagonal_[i]])) {
      info_ = Eigen::NumericalIssue;
      return *this;
    }
  }
  return *this;
}

void Ilu0Preconditioner::apply(double* x) const {
  const auto n = diagonal_.size();
  for (std::size_t i = 0; i < n; ++i) {
    double s = x[i];
    for (int k = outer_[i]; k < diagonal_[i]; ++k) s -= values_[k] * x[inner_[k]];
    x[i] = s;
  }
  for (std::size_t i = n; i-- > 0;) {
    double s = x[i];
    for (int k = diagonal_[i] + 1; k < outer_[i + 1]; ++k) s -= values_[k] * x[inner_[k]];
    x[i] = s / values_[diagonal_[i]];
  }
}

}  // namespace bfsph::solver
