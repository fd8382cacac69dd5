// Drucker-Prager yield for the bed (3.4)-(3.5); softened (3.9), the friction angle is
// reduced by the pore-pressure ratio: tan(phi) = (1 - lambda) tan(phi').
#pragma once

#include "core/types.hpp"
#include "rheology/formulas.hpp"

#include <cmath>
#include <numbers>

namespace df {

struct DruckerPrager {
  Real phi = 0;  // phi' of (3.9), radians
  Real cohesion = 0;
  rheology::DruckerPragerCoefficients unsoftened;

  static DruckerPrager make(Real phi_deg, Real cohesion) {
    DruckerPrager d;
    d.phi = phi_deg * std::numbers::pi_v<Real> / 180.0;
    d.cohesion = cohesion;
    d.unsoftened = rheology::drucker_prager(d.phi, cohesion);
    return d;
  }

  Real stress(Real p, Real lambda, bool soften) const {
    if (soften && lambda > 0)
      return rheology::drucker_prager_yield(
          p, rheology::drucker_prager(rheology::softened_friction(phi, lambda), cohesion));
    return rheology::drucker_prager_yield(p, unsoftened);
  }
  Real lambda(Real bed_lambda, Real /*pore_ratio*/) const { return bed_lambda; }
  Real tan_friction() const { return std::tan(phi); }  // tan(phi'), unsoftened
};

}  // namespace df
