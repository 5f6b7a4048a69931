// ∇φ = J ∇̂φ, ∇·u = u_ξ − h′u_ζ + v_ζ, ∇²φ = c·D̂φ with c = (0, −h″, 1, −2h′, 1 + h′²).
// Bottom-fitted transformation ξ = x, ζ = y − h(x): Fujioka, Tsuji, Mitsume & Asai, eqs. (3)–(8).
#pragma once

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
class TransformedOperators {
 public:
  // dh, d2h: h′ and h″ at each particle's ξ. Only the neighbour list is referenced afterwards.
  void update(const Sph2Geometry& geometry, std::span<const double> dh, std::span<const double> d2h,
              FirstDerivative first = FirstDerivative::corrected_gradient);

  std::span<const double> gradient_x_ij() const { return gradient_x_view_; }
  std::span<const double> gradient_y_ij() const { return gradient_y_view_; }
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
  const NeighbourList* nl_ = nullptr;
  std::vector<double> gradient_x_ij_, gradient_y_ij_, laplacian_ij_;
  std::span<const double> gradient_x_view_, gradient_y_view_;
  bool flat_ = false;
};

}  // namespace bfsph::operators
