// Herschel-Bulkley-Papanastasiou flow (3.2): mu_eff = tau_y (1 - exp(-m g)) / g + K g^(n-1),
// capped at mu_max when one is given.
#pragma once

#include "core/types.hpp"
#include "rheology/formulas.hpp"

#include <algorithm>

namespace df {

struct HBP {
  static constexpr bool viscoplastic = true;

  Real m = 100;     // Papanastasiou exponent
  Real n = 1;       // power-law index
  Real mu_max = 0;  // cap on mu_eff (Pa s), 0 = none

  Real viscosity(Real shear_rate, Real tau_y, Real K) const {
    const Real mu = rheology::effective_viscosity(shear_rate, tau_y, K, m, n);
    return mu_max > 0 ? std::min(mu, mu_max) : mu;
  }
  Real cap() const { return mu_max; }
};

}  // namespace df
