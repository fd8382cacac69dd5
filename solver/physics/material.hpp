// A material as the solver uses it: its EOS, rheology and yield law, with the derived
// constants computed once from its MaterialConfig.
#pragma once

#include "config/case_config.hpp"
#include "physics/rheology.hpp"
#include "physics/tait.hpp"

#include <numbers>
#include <string>

namespace df {

struct Material {
  std::string name;
  Tait eos;
  Rheology rheology = Rheology::Newtonian;
  Real nu = 0;      // kinematic viscosity
  Real K = 0;       // consistency rho_0 nu
  Real m = 100;     // Papanastasiou exponent
  Real n = 1;       // power-law index
  YieldCriterion yield = YieldCriterion::None;
  Real tau_y = 0;   // constant yield stress
  Real phi = 0;     // friction angle, radians (phi' of (3.9) for a bed)
  Real tan_phi = 0;
  Real cohesion = 0;
  Real pore_support = 0;       // MC: share of the pressure carried by pore fluid (lambda_d)
  rheology::DruckerPrager dp;  // unsoftened
  Real mu_max = 0;  // cap on mu_eff, 0 = none

  bool bed = false;      // has a sediment block: pore pressure (3.8)
  Real saturation = 0;   // S
  Tait water;            // EOS of the pore water, evaluated at the bed's density ratio
  Real lambda_max = 0.9;
  bool soften_without_debris = false;  // sediment.softening: yielding

  bool viscoplastic() const { return rheology == Rheology::HBP; }

  // Pore-water pressure (3.8), scaled by the saturation S (the project's extension).
  Real pore_pressure(Real rho) const {
    if (!bed || saturation == 0) return 0.0;
    return saturation * water.pressure(rho * water.rho0() / eos.rho0());
  }

  // Whether (3.9) softens a bed particle: it yields, has pore pressure, and has debris in
  // its support (the paper's rule) or, with sediment.softening: yielding, whatever is
  // around it.
  bool softens(bool yielded, int debris_neighbours, Real lambda) const {
    return bed && yielded && lambda > 0 && (debris_neighbours > 0 || soften_without_debris);
  }

  // Yield stress at pressure p. `soften` applies (3.9) with pore-pressure ratio lambda
  // (where softens() says so).
  Real yield_stress(Real p, Real lambda, bool soften) const {
    switch (yield) {
      case YieldCriterion::None: return 0.0;
      case YieldCriterion::Constant: return tau_y;
      case YieldCriterion::MohrCoulomb: return rheology::mohr_coulomb((1.0 - pore_support) * p, tan_phi, cohesion);
      case YieldCriterion::DruckerPrager:
        if (soften && lambda > 0)
          return rheology::drucker_prager_yield(p, rheology::drucker_prager(rheology::softened_friction(phi, lambda), cohesion));
        return rheology::drucker_prager_yield(p, dp);
    }
    return 0.0;
  }

  static Material from_config(const MaterialConfig& c, Real sound_speed) {
    Material mat;
    mat.name = c.name;
    const Real rho0 = c.reference_density();
    mat.eos = Tait(rho0, sound_speed, c.gamma);
    mat.rheology = c.rheology;
    mat.nu = c.nu;
    mat.K = rho0 * c.nu;
    mat.m = c.m;
    mat.n = c.n;
    mat.yield = c.yield;
    mat.tau_y = c.tau_y;
    mat.phi = c.phi_deg * std::numbers::pi_v<Real> / 180.0;
    mat.tan_phi = std::tan(mat.phi);
    mat.cohesion = c.cohesion;
    mat.pore_support = c.pore_pressure_ratio;
    mat.dp = rheology::drucker_prager(mat.phi, c.cohesion);
    mat.mu_max = c.mu_max;
    if (c.sediment) {
      mat.bed = true;
      mat.saturation = c.sediment->saturation;
      const Real cw = c.sediment->water_sound_speed > 0 ? c.sediment->water_sound_speed : sound_speed;
      // the water EOS is evaluated at the same density ratio as the bed (3.8): its
      // reference is rho_0,w and it is fed rho_i * rho_0,w / rho_0,bed
      mat.water = Tait(c.sediment->water_density, cw, c.sediment->water_gamma);
      mat.lambda_max = c.sediment->lambda_max;
      mat.soften_without_debris = c.sediment->softening == Softening::Yielding;
    }
    return mat;
  }
};

}  // namespace df
