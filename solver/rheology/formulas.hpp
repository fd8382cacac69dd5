// The formulas behind the laws of this folder: Herschel-Bulkley-Papanastasiou rheology
// (3.1)-(3.2) and the yield criteria (Mohr-Coulomb for debris, Drucker-Prager
// (3.4)-(3.5) for the bed), with the pore-pressure softening of the friction angle
// (3.9). Pure functions of scalars, so they can be tested against their formulas in
// isolation.
#pragma once

#include "core/types.hpp"

#include <algorithm>
#include <cmath>

namespace df::rheology {

// The Papanastasiou factor f(x) = (1 - exp(-x)) / x, x = m * shear_rate; f -> 1 as x -> 0.
inline Real papanastasiou_factor(Real x) {
  if (x < 1e-8) return 1.0 - 0.5 * x;
  return -std::expm1(-x) / x;
}

// mu_eff = tau_y (1 - exp(-m g)) / g + K g^(n-1), g = sqrt(2 D:D) the equivalent shear
// rate (docs/model.md). At g -> 0 the first term tends to m tau_y (3.6); for n < 1 the
// power-law term is evaluated at a floor shear rate to stay finite.
inline Real effective_viscosity(Real shear_rate, Real tau_y, Real K, Real m, Real n) {
  constexpr Real kFloor = 1e-9;
  const Real g = std::max(shear_rate, 0.0);
  const Real yield_part = tau_y * m * papanastasiou_factor(m * g);
  const Real power_part = n == 1.0 ? K : K * std::pow(std::max(g, kFloor), n - 1.0);
  return yield_part + power_part;
}

// The yield test of the phase change (section 3.1): the equivalent stress mu_eff g (with
// the viscosity actually used, after any cap) has reached `ratio` times the yield
// stress. Uncapped, mu_eff g >= 0.8 tau_y is the paper's "mutation" of the viscosity:
// the Papanastasiou factor has fallen below about 1/2 (m g > 1.6). Capped, a region
// creeping under a stress below its yield stress is not yielded.
inline bool is_yielded(Real equivalent_stress, Real tau_y, Real ratio, Real shear_rate) {
  if (tau_y <= 0) return shear_rate > 0;
  return equivalent_stress >= ratio * tau_y;
}

// Shear stress in simple shear at rate g: tau_y (1 - exp(-m g)) + K g^n.
inline Real simple_shear_stress(Real g, Real tau_y, Real K, Real m, Real n) {
  return tau_y * -std::expm1(-m * g) + K * std::pow(g, n);
}

// Mohr-Coulomb yield stress for the debris: c + p tan(phi), p clamped at >= 0.
inline Real mohr_coulomb(Real p, Real tan_phi, Real cohesion) { return cohesion + std::max(p, 0.0) * tan_phi; }

// Drucker-Prager coefficients (3.5), written with a positive a:
//   a = 2 sqrt(3) sin(phi) / (3 - sin(phi)),  k = 2 sqrt(3) c cos(phi) / (3 - sin(phi)).
struct DruckerPragerCoefficients {
  Real a = 0;
  Real k = 0;
};

inline DruckerPragerCoefficients drucker_prager(Real phi_rad, Real cohesion) {
  const Real s = std::sin(phi_rad);
  const Real denom = 3.0 - s;
  return {2.0 * std::sqrt(3.0) * s / denom, 2.0 * std::sqrt(3.0) * cohesion * std::cos(phi_rad) / denom};
}

// Drucker-Prager yield stress (3.4): tau_y = a p + k, p clamped at >= 0.
inline Real drucker_prager_yield(Real p, const DruckerPragerCoefficients& c) { return c.a * std::max(p, 0.0) + c.k; }

// Softened friction angle (3.9): tan(phi) = (1 - lambda) tan(phi').
inline Real softened_friction(Real phi_eff_rad, Real lambda) {
  return std::atan((1.0 - lambda) * std::tan(phi_eff_rad));
}

// Pore-pressure ratio lambda = p_pw / p_tot clamped to [0, lambda_max]; 0 where the
// total pressure is not positive.
inline Real pore_pressure_ratio(Real p_pw, Real p_tot, Real lambda_max) {
  if (!(p_tot > 0)) return 0.0;
  return std::clamp(p_pw / p_tot, 0.0, lambda_max);
}

}  // namespace df::rheology
