// A constant yield stress (Bingham-like materials, the slump and Poiseuille tests).
#pragma once

#include "core/types.hpp"

namespace df {

struct ConstantYield {
  Real tau_y = 0;  // Pa

  Real stress(Real /*p*/, Real /*lambda*/, bool /*soften*/) const { return tau_y; }
  Real lambda(Real bed_lambda, Real /*pore_ratio*/) const { return bed_lambda; }
  Real tan_friction() const { return 0.0; }  // none
};

}  // namespace df
