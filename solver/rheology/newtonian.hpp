// Newtonian flow: mu_eff = K = rho_0 nu at every shear rate, no yield stress.
#pragma once

#include "core/types.hpp"

namespace df {

struct Newtonian {
  static constexpr bool viscoplastic = false;

  Real viscosity(Real /*shear_rate*/, Real /*tau_y*/, Real K) const { return K; }
  Real cap() const { return 0; }
};

}  // namespace df
