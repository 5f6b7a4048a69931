// [⟨φ_ξξ⟩ ⟨φ_ζζ⟩ 2⟨φ_ξζ⟩]_i = 2 M_i⁻¹ Σ_j V_j F_ij q_ij (φ_ij − r_ij·⟨∇φ⟩_i), M_i = Σ V F q pᵀ.
// SPH(2): Fujioka, Tsuji, Mitsume & Asai, eqs. (12)–(17); V_k, not the printed V_j, inside A(a,b).
#include "operators/sph2_second_derivatives.hpp"

#include <stdexcept>

#include "operators/matrix_condition.hpp"
#include "operators/morris_laplacian.hpp"
#include "operators/stencil.hpp"

namespace bfsph::operators {

namespace {

// V_j F_ij = r_ij·(V_j ∇̃w_ij)/|r_ij|⁴; coincident pairs carry no curvature information.
double volume_f(double xi_ij, double zeta_ij, double distance_ij, double g_xi, double g_zeta) {
  const double r2 = distance_ij * distance_ij;
  return r2 > 0.0 ? (xi_ij * g_xi + zeta_ij * g_zeta) / (r2 * r2) : 0.0;
}

}  // namespace

void Sph2SecondDerivatives::compute(const CorrectedGradient& gradient,
                                    const Sph2Parameters& parameters) {
  const NeighbourList& nl = gradient.neighbour_list();
  const std::size_t n = nl.particle_count();
  nl_ = &nl;
  gradient_ = &gradient;
  inverse_moment_.resize(n);
  b_.resize(n);
  c_.resize(n);
  condition_.resize(n);
  fallback_.resize(n);

  const auto offsets = nl.offsets();

  std::size_t fallbacks = 0;
  const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) reduction(+ : fallbacks)
  for (std::int64_t i = 0; i < ni; ++i) {
    Eigen::Matrix3d q_moment = Eigen::Matrix3d::Zero();                   // Q_i
    Eigen::Matrix<double, 3, 2> b = Eigen::Matrix<double, 3, 2>::Zero();  // B_i
    Eigen::Matrix<double, 3, 2> c = Eigen::Matrix<double, 3, 2>::Zero();  // C_i
    for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const auto ik = static_cast<std::size_t>(i);
      const double xi_ij = nl.xi_ij(ik, k), zeta_ij = nl.zeta_ij(ik, k);
      const Eigen::Vector3d q(xi_ij * xi_ij, zeta_ij * zeta_ij, xi_ij * zeta_ij);
      const Eigen::RowVector2d r(xi_ij, zeta_ij);
      const auto g_ij = gradient.weight_ij(ik, k);
      const Eigen::RowVector2d g(g_ij[0], g_ij[1]);
      const double vf = volume_f(xi_ij, zeta_ij, nl.distance_ij(ik, k), g_ij[0], g_ij[1]);
      q_moment.noalias() += (vf * q) * q.transpose();
      b.noalias() += (vf * q) * r;
      c.noalias() += q * g;
    }
    const Eigen::Matrix3d m = q_moment - b * c.transpose();
    Eigen::Matrix3d m_inverse = Eigen::Matrix3d::Zero();
    const double condition = invert_with_condition<3>(m, m_inverse);
    const bool degenerate = !(condition <= parameters.max_condition);
    condition_[i] = condition;
    fallback_[i] = degenerate ? 1 : 0;
    fallbacks += degenerate ? 1 : 0;
    if (degenerate) m_inverse.setZero();
    inverse_moment_[i] = m_inverse;
    b_[i] = b;
    c_[i] = c;
  }
  fallback_count_ = fallbacks;
}

Sph2PairWeights Sph2SecondDerivatives::weights_ij(std::size_t i, std::size_t k) const {
  const NeighbourList& nl = *nl_;
  const double xi_ij = nl.xi_ij(i, k), zeta_ij = nl.zeta_ij(i, k),
               distance_ij = nl.distance_ij(i, k);
  const auto [g_xi, g_zeta] = gradient_->weight_ij(i, k);
  if (fallback_[i]) {
    const double half_morris =
        0.5 * morris_weight_ij(gradient_->volume()[static_cast<std::size_t>(nl.neighbours()[k])],
                               xi_ij, zeta_ij, distance_ij, nl.dw_xi_ij()[k], nl.dw_zeta_ij()[k]);
    return {half_morris, half_morris, 0.0, g_xi, g_zeta};
  }
  const Eigen::Matrix3d two_m_inverse = 2.0 * inverse_moment_[i];
  const Eigen::Matrix<double, 2, 3> half_c_t = 0.5 * c_[i].transpose();
  const Eigen::Vector3d q(xi_ij * xi_ij, zeta_ij * zeta_ij, xi_ij * zeta_ij);
  const Eigen::Vector2d g(g_xi, g_zeta);
  const Eigen::Vector3d s =
      two_m_inverse * (volume_f(xi_ij, zeta_ij, distance_ij, g_xi, g_zeta) * q - b_[i] * g);
  const Eigen::Vector2d g2 = g - half_c_t * s;
  return {s[0], s[1], 0.5 * s[2], g2[0], g2[1]};
}

void Sph2SecondDerivatives::apply(std::span<const double> phi, std::span<double> phi_xixi,
                                  std::span<double> phi_zetazeta,
                                  std::span<double> phi_xizeta) const {
  if (nl_ == nullptr) throw std::logic_error("Sph2SecondDerivatives::apply before compute");
  const auto weight = [this](std::size_t i, std::size_t k) {
    const Sph2PairWeights w = weights_ij(i, k);
    return std::array<double, 3>{w.xixi, w.zetazeta, w.xizeta};
  };
  apply_stencils<3>(neighbour_list(), weight, phi, {phi_xixi, phi_zetazeta, phi_xizeta});
}

void Sph2SecondDerivatives::apply_gradient2(std::span<const double> phi, std::span<double> dphi_dxi,
                                            std::span<double> dphi_dzeta) const {
  if (nl_ == nullptr) throw std::logic_error("Sph2SecondDerivatives::apply before compute");
  const auto weight = [this](std::size_t i, std::size_t k) {
    const Sph2PairWeights w = weights_ij(i, k);
    return std::array<double, 2>{w.gradient2_xi, w.gradient2_zeta};
  };
  apply_stencils<2>(neighbour_list(), weight, phi, {dphi_dxi, dphi_dzeta});
}

}  // namespace bfsph::operators
