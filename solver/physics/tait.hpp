// Tait equation of state (1.4): p = B [(rho/rho_0)^gamma - 1], B = C_s0^2 rho_0 / gamma.
#pragma once

#include "core/types.hpp"

#include <cmath>

namespace df {

class Tait {
 public:
  Tait() = default;
  Tait(Real rho0, Real c0, Real gamma)
      : rho0_(rho0), c0_(c0), gamma_(gamma), b_(c0 * c0 * rho0 / gamma), inv_rho0_(1.0 / rho0), seven_(gamma == 7.0) {}

  Real rho0() const { return rho0_; }
  Real c0() const { return c0_; }
  Real gamma() const { return gamma_; }
  Real b() const { return b_; }

  Real pressure(Real rho) const { return b_ * (power(rho * inv_rho0_) - 1.0); }

  // Inverse: the density at which the pressure is p. At p = 0 (every idle wall, each
  // evaluation) it is rho_0 without the call: pow(1, y) is exactly 1.
  Real density(Real p) const { return p == 0 ? rho0_ : rho0_ * std::pow(1.0 + p / b_, 1.0 / gamma_); }

 private:
  Real power(Real r) const {
    if (seven_) {
      const Real r2 = r * r;
      return r2 * r2 * r2 * r;
    }
    return std::pow(r, gamma_);
  }

  Real rho0_ = 1, c0_ = 1, gamma_ = 7, b_ = 1, inv_rho0_ = 1;
  bool seven_ = true;
};

}  // namespace df
