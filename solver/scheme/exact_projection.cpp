#include "scheme/exact_projection.hpp"

#include <cmath>
#include <vector>

namespace bfsph::solver {

void compose_projection_rows(const operators::TransformedOperators& ops, const PpeInputs& in,
                             const WallMirror& walls, SparseMatrix& a, Eigen::VectorXd& rhs,
                             SparseMatrix& scratch) {
  const auto kind = in.kind;
  const auto free_surface = in.free_surface;
  const auto& nl = ops.neighbours();
  const auto n = static_cast<Eigen::Index>(nl.particle_count());
  const auto nb = nl.neighbours();
  using Triplet = Eigen::Triplet<double, int>;
  // G: the corrector's gradient, rows of fluid particles; D: the divergence over fluid columns.
  std::vector<Triplet> gx, gy, dx, dy, exx, exy, eyx, eyy;
  for (std::size_t i = 0; i < nl.particle_count(); ++i) {
    const int row = static_cast<int>(i);
    if (kind[i] == 0) {
      exx.emplace_back(row, row, 1.0);
      eyy.emplace_back(row, row, 1.0);
    } else if (walls.side[i] != WallSide::none && walls.weights.has_fluid[i]) {
      double r00 = -1, r01 = 0, r10 = 0, r11 = -1;
      if (!walls.no_slip && walls.side[i] != WallSide::corner) {
        double nx = 1, ny = 0;
        if (walls.side[i] == WallSide::bed || walls.side[i] == WallSide::lid) {
          const double s = 1 / std::sqrt(1 + walls.dh[i] * walls.dh[i]);
          nx = -walls.dh[i] * s;
          ny = s;
        }
        r00 = 1 - 2 * nx * nx;
        r01 = r10 = -2 * nx * ny;
        r11 = 1 - 2 * ny * ny;
      }
      for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
        const double w = walls.weights.weight_ij(i, k);
        if (w == 0) continue;
        exx.emplace_back(row, nb[k], r00 * w);
        exy.emplace_back(row, nb[k], r01 * w);
        eyx.emplace_back(row, nb[k], r10 * w);
        eyy.emplace_back(row, nb[k], r11 * w);
      }
    }
    if (kind[i] != 0) continue;
    double sx = 0, sy = 0;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
      const auto w = ops.gradient_ij(i, k);
      const int j = nb[k];
      gx.emplace_back(row, j, w[0]);
      gy.emplace_back(row, j, w[1]);
      sx += w[0];
      sy += w[1];
      dx.emplace_back(row, j, w[0]);
      dy.emplace_back(row, j, w[1]);
    }
    gx.emplace_back(row, row, -sx);
    gy.emplace_back(row, row, -sy);
    dx.emplace_back(row, row, -sx);
    dy.emplace_back(row, row, -sy);
  }
  const auto matrix = [n](const std::vector<Triplet>& t) {
    SparseMatrix m(n, n);
    m.setFromTriplets(t.begin(), t.end());
    return m;
  };
  const SparseMatrix mgx = matrix(gx), mgy = matrix(gy), mdx = matrix(dx), mdy = matrix(dy);
  const SparseMatrix mexx = matrix(exx), mexy = matrix(exy), meyx = matrix(eyx), meyy = matrix(eyy);
  // D E: the divergence of a fluid correction with the walls' mirrored share.
  const SparseMatrix dex = SparseMatrix(mdx * mexx) + SparseMatrix(mdy * meyx);
  const SparseMatrix dey = SparseMatrix(mdx * mexy) + SparseMatrix(mdy * meyy);
  const SparseMatrix dg = SparseMatrix(dex * mgx) + SparseMatrix(dey * mgy);
  std::vector<Triplet> out;
  out.reserve(static_cast<std::size_t>(a.nonZeros() + dg.nonZeros()));
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const bool interior = kind[ui] == 0 && free_surface[ui] == 0;
    double diagonal = 0;
    if (interior)
      for (SparseMatrix::InnerIterator it(dg, i); it; ++it)
        if (it.col() == i) diagonal = it.value();
    if (interior && diagonal < 0) {
      for (SparseMatrix::InnerIterator it(dg, i); it; ++it)
        out.emplace_back(static_cast<int>(i), static_cast<int>(it.col()), it.value() / diagonal);
      rhs[i] = (in.rho / in.dt * in.divergence[ui] +
                in.alpha * in.rho * relaxed_deficit(nl, in, ui) / (in.dt * in.dt)) /
               diagonal;
    } else {
      for (SparseMatrix::InnerIterator it(a, i); it; ++it)
        out.emplace_back(static_cast<int>(i), static_cast<int>(it.col()), it.value());
    }
  }
  scratch.resize(n, n);
  scratch.setFromTriplets(out.begin(), out.end());
  a.swap(scratch);
}

}  // namespace bfsph::solver
