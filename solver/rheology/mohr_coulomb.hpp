// Mohr-Coulomb yield for the debris: tau_y = c + (1 - lambda_d) p tan(phi), where lambda_d
// is the share of the pressure carried by pore fluid: the constant yield.pore_pressure_ratio,
// or the particle's own when its pore pressure evolves (pore_pressure, rheology/pore_pressure.hpp);
// that share is also the particle's pore-pressure ratio.
#pragma once

#include "core/types.hpp"
#include "rheology/formulas.hpp"

#include <cmath>
#include <numbers>

namespace df {

struct MohrCoulomb {
  Real phi = 0;  // friction angle, radians
  Real tan_phi = 0;
  Real cohesion = 0;
  Real pore_support = 0;  // lambda_d

  static MohrCoulomb make(Real phi_deg, Real cohesion, Real pore_support) {
    MohrCoulomb mc;
    mc.phi = phi_deg * std::numbers::pi_v<Real> / 180.0;
    mc.tan_phi = std::tan(mc.phi);
    mc.cohesion = cohesion;
    mc.pore_support = pore_support;
    return mc;
  }

  Real stress(Real p, Real lambda, bool /*soften*/) const {
    return rheology::mohr_coulomb((1.0 - lambda) * p, tan_phi, cohesion);
  }
  // the particle's own ratio when its pore pressure evolves (pore_ratio >= 0), else the constant
  Real lambda(Real /*bed_lambda*/, Real pore_ratio) const { return pore_ratio >= 0 ? pore_ratio : pore_support; }
  Real tan_friction() const { return tan_phi; }
};

}  // namespace df
