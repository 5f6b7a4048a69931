// ∇φ = J ∇̂φ, ∇·u = u_ξ − h′u_ζ + v_ζ, ∇²φ = c·D̂φ with c = (0, −h″, 1, −2h′, 1 + h′²).
// Bottom-fitted transformation ξ = x, ζ = y − h(x): Fujioka, Tsuji, Mitsume & Asai, eqs. (3)–(8).
#include "operators/transformed_operators.hpp"

#include <cstdint>
#include <stdexcept>

#include "operators/stencil.hpp"

namespace bfsph::operators {

void TransformedOperators::update(const Sph2Geometry& geometry, std::span<const double> dh,
                                  std::span<const double> d2h, FirstDerivative first) {
  const NeighbourList& nl = geometry.neighbour_list();
  const std::size_t n = nl.particle_count();
  if (dh.size() != n || d2h.size() != n)
    throw std::invalid_argument("TransformedOperators: dh/d2h size mismatch");
  nl_ = &nl;
  const std::size_t pairs = nl.pair_count();
  laplacian_ij_.resize(pairs);

  const auto& sph2 = geometry.second_derivatives();
  const bool second_order = first == FirstDerivative::second_order;
  const auto g_xi = second_order ? sph2.gradient2_xi_ij() : geometry.gradient().weight_xi_ij();
  const auto g_zeta =
      second_order ? sph2.gradient2_zeta_ij() : geometry.gradient().weight_zeta_ij();
  const auto s_xixi = sph2.weight_xixi_ij(), s_zetazeta = sph2.weight_zetazeta_ij();
  const auto s_xizeta = sph2.weight_xizeta_ij();
  const auto offsets = nl.offsets();
  const auto ni = static_cast<std::int64_t>(n);
  // Over a flat bed (h ≡ 0) the transformation is the identity: the gradient weights are the
  // computational plane's own (no copy) and the Laplacian is s^ξξ + s^ζζ, so a flat scene pays
  // nothing for the bottom-fitted terms.
  bool flat = true;
  for (std::size_t i = 0; i < n && flat; ++i) flat = dh[i] == 0 && d2h[i] == 0;
  flat_ = flat;
  if (flat) {
    gradient_x_view_ = g_xi;
    gradient_y_view_ = g_zeta;
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < pairs; ++k) laplacian_ij_[k] = s_xixi[k] + s_zetazeta[k];
    return;
  }
  gradient_x_ij_.resize(pairs);
  gradient_y_ij_.resize(pairs);
  gradient_x_view_ = gradient_x_ij_;
  gradient_y_view_ = gradient_y_ij_;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ni; ++i) {
    const double dh_i = dh[i], d2h_i = d2h[i], c_zetazeta = 1.0 + dh_i * dh_i;
    for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      gradient_x_ij_[k] = g_xi[k] - dh_i * g_zeta[k];
      gradient_y_ij_[k] = g_zeta[k];
      laplacian_ij_[k] =
          -d2h_i * g_zeta[k] + s_xixi[k] - 2.0 * dh_i * s_xizeta[k] + c_zetazeta * s_zetazeta[k];
    }
  }
}

void TransformedOperators::gradient(std::span<const double> phi, std::span<double> dphi_dx,
                                    std::span<double> dphi_dy) const {
  if (nl_ == nullptr) throw std::logic_error("TransformedOperators used before update");
  apply_stencil(*nl_, gradient_x_view_, phi, dphi_dx);
  apply_stencil(*nl_, gradient_y_view_, phi, dphi_dy);
}

void TransformedOperators::gradient_about(std::span<const double> phi,
                                          std::span<const double> centre, std::span<double> dphi_dx,
                                          std::span<double> dphi_dy) const {
  const NeighbourList& nl = neighbours();
  const std::size_t n = nl.particle_count();
  if (phi.size() != n || centre.size() != n || dphi_dx.size() != n || dphi_dy.size() != n)
    throw std::invalid_argument("TransformedOperators::gradient_about: size mismatch");
  const auto offsets = nl.offsets();
  const auto neighbours = nl.neighbours();
  const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ni; ++i) {
    double gx = 0.0, gy = 0.0;
    for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const double d = phi[neighbours[k]] - centre[i];
      gx += gradient_x_view_[k] * d;
      gy += gradient_y_view_[k] * d;
    }
    dphi_dx[i] = gx;
    dphi_dy[i] = gy;
  }
}

const NeighbourList& TransformedOperators::neighbours() const {
  if (nl_ == nullptr) throw std::logic_error("TransformedOperators used before update");
  return *nl_;
}

void TransformedOperators::divergence(std::span<const double> u, std::span<const double> v,
                                      std::span<double> div) const {
  if (nl_ == nullptr) throw std::logic_error("TransformedOperators used before update");
  const NeighbourList& nl = *nl_;
  const std::size_t n = nl.particle_count();
  if (u.size() != n || v.size() != n || div.size() != n)
    throw std::invalid_argument("TransformedOperators::divergence: size mismatch");
  const auto offsets = nl.offsets();
  const auto neighbours = nl.neighbours();
  const auto ni = static_cast<std::int64_t>(n);
  // Written out rather than two apply_stencil calls so that no scratch field is needed; it is the
  // same Σ_j a_ij (u_j − u_i) + b_ij (v_j − v_i) with the gradient weights.
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ni; ++i) {
    double sum = 0.0;
    for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const auto j = neighbours[k];
      sum += gradient_x_view_[k] * (u[j] - u[i]) + gradient_y_view_[k] * (v[j] - v[i]);
    }
    div[i] = sum;
  }
}

void TransformedOperators::laplacian(std::span<const double> phi,
                                     std::span<double> laplacian) const {
  if (nl_ == nullptr) throw std::logic_error("TransformedOperators used before update");
  apply_stencil(*nl_, laplacian_ij_, phi, laplacian);
}

}  // namespace bfsph::operators
