#include "scheme/assemble_ppe.hpp"

#include <algorithm>

#include "operators/morris_laplacian.hpp"

namespace bfsph::solver {

namespace {

// 1 − C_i/C_i⁰ where the relaxation acts, else 0. By default only compression is relaxed: near
// the free surface C_i < C0 because the support is cut, not because the fluid expanded, and
// relaxing that deficit would pull the surface down.
double relaxed_deficit(const operators::NeighbourList& nl, const PpeInputs& in, std::size_t i) {
  const double deficit = 1 - in.number_density[i] / in.reference_density[i];
  if (deficit <= 0 || in.relaxation == Relaxation::both) return deficit;
  if (in.relaxation == Relaxation::compression) return 0;
  const auto nb = nl.neighbours();
  for (std::size_t k = nl.begin(i); k < nl.end(i); ++k)
    if (in.free_surface[static_cast<std::size_t>(nb[k])]) return 0;
  return deficit;
}

// Sorts a row by column (factorisations expect ordered indices; the columns are distinct). An
// entry's place is the number of columns below its own: counting them has no branch, where an
// insertion sort mispredicts at nearly every step on the rows of a disordered flow (CADAM at
// t = 40 s: the assembly took 3.3 times as long as on the initial lattice).
void sort_row(int* inner, double* values, std::size_t len) {
  constexpr std::size_t ranked = 256;
  if (len <= ranked) {
    int cols[ranked];
    double vals[ranked];
    std::copy(inner, inner + len, cols);
    std::copy(values, values + len, vals);
    for (std::size_t e = 0; e < len; ++e) {
      const int col = cols[e];
      int place = 0;  // an int, as the columns are, so that the count vectorises
      for (std::size_t f = 0; f < len; ++f) place += static_cast<int>(cols[f] < col);
      inner[place] = col;
      values[place] = vals[e];
    }
    return;
  }
  for (std::size_t e = 1; e < len; ++e) {  // a row this long is rare: insertion sort
    const int col = inner[e];
    const double val = values[e];
    std::size_t f = e;
    for (; f > 0 && inner[f - 1] > col; --f) {
      inner[f] = inner[f - 1];
      values[f] = values[f - 1];
    }
    inner[f] = col;
    values[f] = val;
  }
}

}  // namespace

std::size_t assemble_ppe(const operators::NeighbourList& nl, std::span<const double> laplacian_ij,
                         const WallExtrapolation& walls, const PpeInputs& in, SparseMatrix& a,
                         Eigen::VectorXd& rhs) {
  const auto n = nl.particle_count();
  const auto nb = nl.neighbours();
  const auto lap = laplacian_ij;
  // Every row holds its neighbours and the diagonal (identity rows store zeros off it), so the
  // pattern is known before any value: offsets[i] + i is where row i starts.
  a.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  // resize() emptied the storage, so growing it copies nothing; 1/8 headroom (as the pair
  // buffers, operators/rewritten_buffer.hpp) keeps a creeping pair count from reallocating the
  // matrix on every new maximum, which resizeNonZeros (exact size) would.
  a.data().resize(static_cast<Eigen::Index>(nl.pair_count() + n), 0.125);
  int* outer = a.outerIndexPtr();
  int* inner = a.innerIndexPtr();
  double* values = a.valuePtr();
  rhs.resize(static_cast<Eigen::Index>(n));
  std::size_t replaced = 0;
#pragma omp parallel for schedule(static) reduction(+ : replaced)
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t row = nl.begin(i) + i;
    outer[i] = static_cast<int>(row);
    if (i + 1 == n) outer[n] = static_cast<int>(nl.end(i) + n);
    std::size_t pos = row;
    double diagonal = 0;
    const bool fluid = in.kind[i] == 0;
    const bool dirichlet = fluid ? in.free_surface[i] != 0 : !walls.has_fluid[i];
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k, ++pos) {
      inner[pos] = nb[k];
      double value = 0;
      if (dirichlet)
        value = 0;
      else if (fluid)
        value = lap[k];
      else
        value = -walls.weight_ij(i, k);
      values[pos] = value;
      diagonal -= fluid ? value : 0.0;
    }
    if (fluid && !dirichlet && diagonal >= 0 && !in.volume.empty()) {
      diagonal = 0;
      for (std::size_t k = nl.begin(i), q = row; k < nl.end(i); ++k, ++q) {
        values[q] = operators::morris_weight_ij(
            in.volume[static_cast<std::size_t>(nb[k])], nl.xi_ij(i, k), nl.zeta_ij(i, k),
            nl.distance_ij(i, k), nl.dw_xi_ij()[k], nl.dw_zeta_ij()[k]);
        diagonal -= values[q];
      }
      ++replaced;
    }
    inner[pos] = static_cast<int>(i);
    // Fluid rows are divided by their diagonal so that every row has a unit diagonal: the
    // Laplacian rows (~1/dx²) and the wall rows (~1) then weigh alike in the residual.
    const double scale = fluid && !dirichlet && diagonal != 0 ? 1 / diagonal : 1.0;
    values[pos] = dirichlet || !fluid ? 1.0 : diagonal;
    const std::size_t len = pos - row + 1;
    for (std::size_t e = 0; e < len; ++e) values[row + e] *= scale;
    sort_row(inner + row, values + row, len);
    const auto r = static_cast<Eigen::Index>(i);
    if (fluid && dirichlet)
      rhs[r] = in.surface_pressure[i];
    else if (fluid)
      rhs[r] = scale * (in.rho / in.dt * in.divergence[i] +
                        in.alpha * in.rho * relaxed_deficit(nl, in, i) / (in.dt * in.dt));
    else
      rhs[r] = 0.0;
  }
  return replaced;
}

}  // namespace bfsph::solver
