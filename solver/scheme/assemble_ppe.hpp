// ∇²qⁿ⁺¹ = (ρ0/Δt) ∇·u* + α (ρ0 − ρ*)/Δt² for q = p + ρ g y (fluid rows: c·D̂ stencil), q given
// on surface rows, q_w − Σ_f w_wf q_f = 0 on wall rows. Asai et al. 2012; Adami et al. 2012.
#pragma once

#include <Eigen/SparseCore>
#include <cstdint>
#include <span>
#include <vector>

#include "operators/transformed_operators.hpp"
#include "scheme/wall_boundary.hpp"

namespace bfsph::solver {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

// Where α(ρ0 − ρ*)/Δt² acts (`ppe.relaxation`): on compression only, also on expansion where no
// surface particle is in the support, or on both everywhere.
enum class Relaxation { compression, interior, both };

struct PpeInputs {
  std::span<const std::int32_t> kind;
  std::span<const std::int32_t> free_surface;
  std::span<const double> surface_pressure;   // Dirichlet value (of q) of surface rows
  std::span<const double> divergence;         // ∇·u*
  std::span<const double> number_density;     // C_i
  std::span<const double> reference_density;  // C_i⁰: what C_i reads at rest
  double rho = 1000, alpha = 0, dt = 0;
  Relaxation relaxation = Relaxation::compression;
  // Particle volumes for the Morris fallback of non-elliptic rows; empty: no fallback.
  std::span<const double> volume = {};
};

// Fills the matrix (rows sorted by column, the neighbour pattern plus the diagonal) and the
// right-hand side. Rows are written in parallel straight into the compressed arrays.
// A fluid row whose stencil sums to a diagonal ≥ 0 is not a Laplacian at all (SPH(2) on a torn
// thin layer: 55 such rows in 2 s of the CADAM bore at dx = 0.04, diagonals up to +8e4 m⁻², each
// a garbage q that kicked its neighbours); with in.volume given it takes the Morris weights,
// which are positive for a monotone kernel. Returns how many rows did.
std::size_t assemble_ppe(const operators::NeighbourList& nl, std::span<const double> laplacian_ij,
                         const WallExtrapolation& walls, const PpeInputs& in, SparseMatrix& a,
                         Eigen::VectorXd& rhs);

}  // namespace bfsph::solver
