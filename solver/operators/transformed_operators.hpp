// ∇φ = J ∇̂φ, ∇·u = u_ξ − h′u_ζ + v_ζ, ∇²φ = c·D̂φ with c = (0, −h″, 1, −2h′, 1 + h′²).
// Bottom-fitted transformation ξ = x, ζ = y − h(x): Fujioka, Tsuji, Mitsume & Asai, eqs. (3)–(8).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "operators/sph2_geometry.hpp"

namespace bfsph::operators {

// Which first-derivative stencil enters J∇̂φ, the divergence and the −h″φ_ζ term of c·D̂φ.
enum class FirstDerivative {
  corrected_gradient,  // the paper's choice: exact for linear fields
  second_order,        // SPH(2)'s by-product: exact for quadratics on disordered particles too
};

// Physical-plane operators as stencils over the computational-plane neighbour list. Per pair:
//   gradient  a^x_ij = g^ξ_ij − h′_i g^ζ_ij, a^y_ij = g^ζ_ij (the divergence uses the same pair);
//   Laplacian a_ij = −h″_i g^ζ_ij + s^ξξ_ij − 2h′_i s^ξζ_ij + (1 + h′_i²) s^ζζ_ij,
// so the PPE row of particle i is {a_ij} off the diagonal and −Σ_j a_ij on it (non-symmetric).
// Only the Laplacian is stored per pair: the gradient pair is two products away from the
// first-derivative weights, which are stored anyway, so keeping it too would cost 16 bytes per
// pair of memory and bandwidth for nothing (the values are the same to the bit).
class TransformedOperators {
 public:
  // dh, d2h: h′ and h″ at each particle's ξ (copied). The neighbour list and the geometry's
  // corrected-gradient weights are referenced afterwards: keep the geometry unchanged meanwhile.
  void update(const Sph2Geometry& geometry, std::span<const double> dh, std::span<const double> d2h,
              FirstDerivative first = FirstDerivative::corrected_gradient);

  // (a^x_ij, a^y_ij) of particle i's neighbour entry k (nl.begin(i) <= k < nl.end(i)).
  std::array<double, 2> gradient_ij(std::size_t i, std::size_t k) const {
    const auto g = first_derivative_ij(i, k);
    return {g[0] - dh_[i] * g[1], g[1]};
  }
  // True when h′ = h″ = 0 at every particle: the gradient is the computational-plane one itself.
  bool flat() const { return flat_; }
  std::span<const double> laplacian_ij() const { return laplacian_ij_; }

  void gradient(std::span<const double> phi, std::span<double> dphi_dx,
                std::span<double> dphi_dy) const;
  // Σ_j a_ij (φ_j − φ̂_i): the gradient with the centre value φ̂_i in place of φ_i (the same as
  // gradient() when φ̂ = φ, since the weights reproduce constants).
  void gradient_about(std::span<const double> phi, std::span<const double> centre,
                      std::span<double> dphi_dx, std::span<double> dphi_dy) const;
  const NeighbourList& neighbours() const;
  // Scratch-free: applies the x-weights to u and the y-weights to v and adds.
  void divergence(std::span<const double> u, std::span<const double> v,
                  std::span<double> div) const;
  void laplacian(std::span<const double> phi, std::span<double> laplacian) const;

 private:
  // The computational-plane weights g_ij: the corrected gradient's, or the second-order
  // gradient's (kept here, since SPH(2) stores no pair weights).
  std::array<double, 2> first_derivative_ij(std::size_t i, std::size_t k) const {
    if (second_order_) return {gradient2_xi_ij_[k], gradient2_zeta_ij_[k]};
    return gradient_->weight_ij(i, k);
  }

  const NeighbourList* nl_ = nullptr;
  const CorrectedGradient* gradient_ = nullptr;
  std::vector<double> dh_, laplacian_ij_;
  std::vector<double> gradient2_xi_ij_, gradient2_zeta_ij_;
  bool second_order_ = false;
  bool flat_ = false;
};

}  // namespace bfsph::operators
