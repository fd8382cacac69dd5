// The debris's evolving pore pressure (material key pore_pressure; docs/model.md, "Pore
// pressure of the debris"): D-Claw's dilatancy and drainage (Iverson & George 2014, Proc.
// R. Soc. A 470: 20130819, eqs. 3.14-3.30; George & Iverson 2014, 20130820, Table 2),
// carried by each particle as its effective pressure sigma' (the share of the pressure
// the grains carry) and solid volume fraction m:
//
//   dsigma'/dt = gdot tan(psi) / alpha + (sigma'_d - sigma') / T
//   dm/dt      = m alpha (sigma'_d - sigma') / T
//
// with sigma'_d = (1 - rho_f/rho) p the drained value (hydrostatic pore fluid in a column
// of the mixture), alpha = a / (m (sigma' + sigma_0)) the compressibility, tan(psi) =
// m - m_crit / (1 + sqrt(N)) the dilatancy, N = mu_f gdot / (rho_s gdot^2 delta^2 +
// sigma'), k = k0 exp((0.6 - m)/0.04) the permeability, T = 4 h^2 alpha mu_f / (pi^2 k)
// the first drainage mode of a layer h deep (impermeable bed, drained surface; over a
// draining bed both faces, below), and
// gdot = 2 |u| / h D-Claw's shear rate. sigma' is kept >= 0 (not <= p: a momentary dip of
// the SPH pressure must not cut it for good). A dense mixture (m > m_eq) dilates under shear
// and sucks fluid in (sigma' rises, the flow strengthens); a loose one contracts and
// liquefies. The pore-pressure ratio is lambda = 1 - sigma'/p.
#pragma once

#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace df {

struct PorePressureConfig {
  Real solid_fraction = 0.61;           // m0, initial
  Real critical_solid_fraction = 0.64;  // m_crit
  Real permeability = 2.5e-11;          // k0 (m^2) at m = 0.6
  Real fluid_viscosity = 0.005;         // mu_f (Pa s)
  Real fluid_density = 1100;            // rho_f (kg/m^3)
  Real grain_density = 2700;            // rho_s (kg/m^3)
  Real compressibility = 0.03;          // a (-)
  Real reference_stress = 1000;         // sigma_0 (Pa)
  Real grain_size = 0.001;              // delta (m), the grain-collision length
  Real column = 0.5;                    // width (m) of the columns that measure the flow depth h
  // grain-size segregation (off at 0): beta of the coarse grains' flux beta chi (1 - chi) u
  // relative to the mixture, chi their initial fraction, and the permeability's factor
  // 10^(decades (chi - chi_0)) (docs/model.md, "Segregation")
  Real segregation = 0;       // beta, in [0, 1]: 0 plug flow, 1 simple shear
  bool segregation_from_profile = false;  // `segregation: profile`: beta of each column's velocity profile
  Real coarse_fraction = 0.5; // chi_0
  // S d (m): the coarse grains rise through the flow at S d gdot, so a column h deep sorts
  // vertically in h / (S d gdot) and the flux grows with it; 0: sorted from the start
  Real sorting_length = 0;
  Real coarse_permeability_decades = 4;

  bool segregates() const { return segregation > 0 || segregation_from_profile; }
  bool sorts() const { return segregates() && sorting_length > 0; }  // with a sorting time
};

namespace pore {

struct Rates {
  Real sigma = 0;  // dsigma'/dt (Pa/s)
  Real m = 0;      // dm/dt (1/s)
};

// The share of a parcel's pores that its pore fluid fills: 1, or with segregation its
// fines' share against the start's, (1 - chi)/(1 - chi_0) at most 1 (the fluid travels
// with the fines; a parcel of coarse grains only is an unsaturated framework).
inline Real saturation(const PorePressureConfig& c, Real chi) {
  if (!c.segregates()) return 1.0;
  return std::clamp<Real>((1.0 - chi) / (1.0 - c.coarse_fraction), 0.0, 1.0);
}

// sigma' of a parcel whose pore fluid is hydrostatic: (1 - s rho_f / rho) p.
inline Real drained(const PorePressureConfig& c, Real p, Real rho, Real chi = 0) {
  return (1.0 - saturation(c, chi) * c.fluid_density / rho) * std::max<Real>(p, 0.0);
}

inline Real compressibility(const PorePressureConfig& c, Real m, Real sigma) {
  return c.compressibility / (m * (std::max<Real>(sigma, 0.0) + c.reference_stress));
}

inline Real tan_psi(const PorePressureConfig& c, Real m, Real sigma, Real gdot) {
  const Real grains = c.grain_density * gdot * gdot * c.grain_size * c.grain_size + std::max<Real>(sigma, 0.0);
  const Real N = grains > 0 ? c.fluid_viscosity * gdot / grains : 0.0;
  return m - c.critical_solid_fraction / (1.0 + std::sqrt(N));
}

// k(m), times 10^(decades (chi - chi_0)) with segregation (a coarse-rich mixture drains faster)
inline Real permeability(const PorePressureConfig& c, Real m, Real chi = 0) {
  const Real k = c.permeability * std::exp((0.6 - m) / 0.04);
  if (!c.segregates()) return k;
  return k * std::pow(10.0, c.coarse_permeability_decades * (chi - c.coarse_fraction));
}

inline Real drainage_time(const PorePressureConfig& c, Real h, Real alpha, Real k) {
  constexpr Real pi2 = std::numbers::pi_v<Real> * std::numbers::pi_v<Real>;
  return 4.0 * h * h * alpha * c.fluid_viscosity / (pi2 * k);
}

// The rates of a particle with effective pressure sigma, solid fraction m, pressure p,
// density rho, speed relative to the bed u, in a flow h deep, coarse fraction chi, over a
// base that drains the share b of the contact (0: the impermeable flume floor or a
// saturated bed, whose pore water takes the load; 1 a dry bed, whose open pores drain it,
// base_drainage below): the layer then drains at both faces, its first mode T / 4, and
// toward no pore pressure, the free drainage of a layer on an open base; b between the two
// interpolates both.
inline Rates rates(const PorePressureConfig& c, Real sigma, Real m, Real p, Real rho, Real u, Real h, Real chi = 0,
                   Real b = 0) {
  const Real alpha = compressibility(c, m, sigma);
  const Real gdot = 2.0 * u / h;
  const Real T = drainage_time(c, h, alpha, permeability(c, m, chi)) / (1.0 + 3.0 * b);
  const Real hydrostatic = drained(c, p, rho, chi);
  const Real target = hydrostatic + b * (std::max<Real>(p, 0.0) - hydrostatic);  // exactly hydrostatic at b = 0
  const Real drain = (target - sigma) / T;
  Rates r;
  r.sigma = (gdot > 0 ? gdot * tan_psi(c, m, sigma, gdot) / alpha : 0.0) + drain;
  r.m = m * alpha * drain;
  return r;
}

// The share of the contact that a bed drains: 1 - B, B its undrained load transfer
// (Material::load_transfer: the share of a load its pore water takes, 0 for a dry bed).
inline Real base_drainage(Real load_transfer) { return 1.0 - load_transfer; }

// The pore-pressure ratio of a particle: the share of its pressure the fluid carries.
inline Real ratio(Real sigma, Real p) { return p > 0 ? std::clamp<Real>(1.0 - sigma / p, 0.0, 1.0) : 0.0; }

}  // namespace pore
}  // namespace df
