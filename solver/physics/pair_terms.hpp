// The pairwise terms of the governing equations, one small function each. The
// neighbour loops in simulation.cpp call them in the order of the paper's equations.
// Notation: r = x_i - x_j, grad = grad_i W_ij = F(r) r, v = v_i - v_j, V_j = m_j / rho_j.
#pragma once

#include "core/types.hpp"

#include <algorithm>
#include <cmath>

namespace df::terms {

// Continuity (1.1): drho_i/dt += rho_i V_j (v_i - v_j) . grad_i W_ij
template <int D>
inline Real continuity(Real rho_i, Real V_j, const Vec<D>& v, const Vec<D>& grad) {
  return rho_i * V_j * v.dot(grad);
}

// Density diffusion (delta-SPH), same material only. Molteni & Colagrossi (2009):
//   D_i = 2 delta h c0 sum_j (rho_j - rho_i) (x_j - x_i) . grad_i W_ij / (r^2 + eta^2) V_j
// Fourtakas et al. (2019) subtracts the hydrostatic part rho^H_ji of the difference,
// here linearised: rho^H_ji = rho_0 g . (x_j - x_i) / c0^2 (exact to O(rho g h / B)).
// With grad = F r: (x_j - x_i) . grad = -F r^2.
inline Real diffusion(Real delta_h_c0, Real drho_ji, Real F, Real r2, Real eta2, Real V_j) {
  return 2.0 * delta_h_c0 * drho_ji * (-F * r2) / (r2 + eta2) * V_j;
}

// Pressure term of (1.2): -m_j (P_i + P_j) / (rho_i rho_j) grad_i W_ij
template <int D>
inline Vec<D> pressure(Real m_j, Real p_i, Real p_j, Real inv_rho_i, Real inv_rho_j, const Vec<D>& grad) {
  return (-m_j * (p_i + p_j) * inv_rho_i * inv_rho_j) * grad;
}

// Viscous-stress term of (1.2): m_j (tau_i + tau_j) / (rho_i rho_j) . grad_i W_ij
template <int D>
inline Vec<D> stress(Real m_j, const Mat<D>& tau_sum, Real inv_rho_i, Real inv_rho_j, const Vec<D>& grad) {
  return (m_j * inv_rho_i * inv_rho_j) * (tau_sum * grad);
}

// h (v . r) / (r^2 + eta^2): the viscous signal of the pair (Monaghan's mu_ij).
template <int D>
inline Real mu_ij(Real h, const Vec<D>& v, const Vec<D>& r, Real r2, Real eta2) {
  return h * v.dot(r) / (r2 + eta2);
}

// Monaghan (1992) artificial viscosity, approaching pairs only:
//   -m_j Pi_ij grad_i W_ij,  Pi_ij = -alpha c_bar mu_ij / rho_bar
template <int D>
inline Vec<D> artificial_viscosity(Real m_j, Real alpha, Real c_bar, Real rho_bar, Real mu, const Vec<D>& grad) {
  if (mu >= 0) return Vec<D>::Zero();
  const Real pi_ij = -alpha * c_bar * mu / rho_bar;
  return (-m_j * pi_ij) * grad;
}

// Laminar viscosity (Lo & Shao 2002, as in DualSPHysics):
//   m_j 4 nu (r . grad) / ((rho_i + rho_j)(r^2 + eta^2)) v_ij, with r . grad = F r^2
template <int D>
inline Vec<D> laminar_viscosity(Real m_j, Real nu, Real rho_i, Real rho_j, Real F, Real r2, Real eta2,
                                const Vec<D>& v) {
  return (m_j * 4.0 * nu * F * r2 / ((rho_i + rho_j) * (r2 + eta2))) * v;
}

// Viscous term of (1.2) with the particles' effective viscosities (Morris et al. 1997,
// Shao & Lo 2003): m_j (mu_i + mu_j) / (rho_i rho_j) (r . grad) / (r^2 + eta^2) v_ij.
// It approximates div(mu grad u), which is div(tau) for plane shear flows, and unlike the
// double summation of the stress it damps particle-scale (odd-even) velocity modes.
template <int D>
inline Vec<D> morris_viscosity(Real m_j, Real mu_sum, Real inv_rho_i, Real inv_rho_j, Real F, Real r2, Real eta2,
                               const Vec<D>& v) {
  return (m_j * mu_sum * inv_rho_i * inv_rho_j * F * r2 / (r2 + eta2)) * v;
}

// Deviatoric strain rate (3.3): sym(grad u) - tr(grad u)/3 I (also in 2-D, where the
// out-of-plane component -tr/3 enters D:D).
template <int D>
inline Mat<D> deviatoric_strain_rate(const Mat<D>& L) {
  const Real third_trace = L.trace() / 3.0;
  Mat<D> S = 0.5 * (L + L.transpose());
  S.diagonal().array() -= third_trace;
  return S;
}

// Equivalent shear rate sqrt(2 D:D); simple shear du/dy = g gives g.
template <int D>
inline Real equivalent_shear_rate(const Mat<D>& S, Real trace) {
  Real dd = S.squaredNorm();
  if constexpr (D == 2) dd += trace * trace / 9.0;  // the out-of-plane deviator
  return std::sqrt(2.0 * dd);
}

}  // namespace df::terms
