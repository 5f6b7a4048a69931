// ∇φ = J ∇̂φ, ∇·u = u_ξ − h′u_ζ + v_ζ, ∇²φ = c·D̂φ with c = (0, −h″, 1, −2h′, 1 + h′²).
// Bottom-fitted transformation ξ = x, ζ = y − h(x): Fujioka, Tsuji, Mitsume & Asai, eqs. (3)–(8).
#include "operators/transformed_operators.hpp"

#include <cstdint>
#include <stdexcept>

#include "operators/rewritten_buffer.hpp"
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
  resize_for_overwrite(laplacian_ij_, pairs);
  dh_.assign(dh.begin(), dh.end());

  const auto& sph2 = geometry.second_derivatives();
  const bool second_order = first == FirstDerivative::second_order;
  second_order_ = second_order;
  gradient_ = &geometry.gradient();
  if (second_order) {
    resize_for_overwrite(gradient2_xi_ij_, pairs);
    resize_for_overwrite(gradient2_zeta_ij_, pairs);
  }
  const auto offsets = nl.offsets();
  const auto ni = static_cast<std::int64_t>(n);
  // Over a flat bed (h ≡ 0) the transformation is the identity and the Laplacian is s^ξξ + s^ζζ,
  // so a flat scene pays nothing for the bottom-fitted terms.
  bool flat = true;
  for (std::size_t i = 0; i < n && flat; ++i) flat = dh[i] == 0 && d2h[i] == 0;
  flat_ = flat;
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < ni; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const double dh_i = dh[i], d2h_i = d2h[i], c_zetazeta = 1.0 + dh_i * dh_i;
    for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const Sph2PairWeights w = sph2.weights_ij(i, k);
      if (second_order) {
        gradient2_xi_ij_[k] = w.gradient2_xi;
        gradient2_zeta_ij_[k] = w.gradient2_zeta;
      }
      laplacian_ij_[k] = flat ? w.xixi + w.zetazeta
                              : -d2h_i * first_derivative_ij(i, k)[1] + w.xixi -
                                    2.0 * dh_i * w.xizeta + c_zetazeta * w.zetazeta;
    }
  }
}

void TransformedOperators::gradient(std::span<const double> phi, std::span<double> dphi_dx,
                                    std::span<double> dphi_dy) const {
  gradient_about(phi, phi, dphi_dx, dphi_dy);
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
      const auto a = gradient_ij(static_cast<std::size_t>(i), k);
      const double d = phi[neighbours[k]] - centre[i];
      gx += a[0] * d;
      gy += a[1] * d;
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
  // One pass, so that no scratch field is needed: Σ_j a^x_ij (u_j − u_i) + a^y_ij (v_j − v_i).
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ni; ++i) {
    double sum = 0.0;
    for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const auto j = neighbours[k];
      const auto a = gradient_ij(static_cast<std::size_t>(i), k);
      sum += a[0] * (u[j] - u[i]) + a[1] * (v[j] - v[i]);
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
