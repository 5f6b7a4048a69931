// The PPE operator of an exact projection: the fluid rows are D G, the corrected divergence of
// the corrector's own gradient (Cummins & Rudman, JCP 152, 1999), instead of an independent
// Laplacian. Then D u^{n+1} = 0 holds to the solver's tolerance in every interior row, where the
// SPH(2) Laplacian L leaves (D G − L) q as a residual divergence each step.
#pragma once

#include <cstdint>
#include <span>

#include "operators/transformed_operators.hpp"
#include "scheme/assemble_ppe.hpp"

namespace bfsph::solver {

// Replaces the interior fluid rows of `a` (assembled by assemble_ppe, unit diagonal) by the rows
// of D G, scaled to a unit diagonal, and rescales their right-hand side to match. Wall and dummy
// velocities are not corrected, so the composition runs over fluid columns of D only. A row whose
// D G diagonal is not negative keeps its assembled row. `scratch` is reused between steps.
// Wall and dummy velocities mirror their fluid neighbours' (wall_velocity): u_w = R_w Σ_f w_wf u_f,
// so a correction of the fluid moves them too, and the constraint holds for the mirrored field.
struct WallMirror {
  const WallExtrapolation& weights;
  std::span<const WallSide> side;
  std::span<const double> dh;
  bool no_slip = false;
};

void compose_projection_rows(const operators::TransformedOperators& ops, const PpeInputs& in,
                             const WallMirror& walls, SparseMatrix& a, Eigen::VectorXd& rhs,
                             SparseMatrix& scratch);

}  // namespace bfsph::solver
