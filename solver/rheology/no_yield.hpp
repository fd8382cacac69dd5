// No yield stress.
#pragma once

#include "core/types.hpp"

namespace df {

struct NoYield {
  Real stress(Real /*p*/, Real /*lambda*/, bool /*soften*/) const { return 0.0; }
  Real lambda(Real bed_lambda, Real /*pore_ratio*/) const { return bed_lambda; }
  Real tan_friction() const { return 0.0; }  // none
};

}  // namespace df
