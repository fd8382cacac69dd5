// Coulomb friction on the walls (walls.slip: coulomb; docs/model.md, "Walls"): a basal
// traction tau_b = (1 - lambda) sigma_n tan(phi_bed) against the slip, for a rough bed
// whose strength does not depend on the particle spacing (D-Claw's basal friction, George
// & Iverson 2014, without its dilatancy term), plus with walls.turbulence xi Voellmy's
// resistance rho g |U|^2 / xi (the hazard models' velocity-squared basal drag): U the
// depth-averaged velocity of the particle's column with walls.turbulence_column > 0 (the
// law as the depth-averaged models write it: near the bed the particle's own slip is the
// speed at half a spacing up, which moves with dp), else the particle's own slip u_t. It
// acts against the particle's own slip, so it only ever dissipates. sigma_n, the normal stress at the wall, is the mean over the
// particle's wall pairs of (p_i + p_j)/2, weighted by V_j |grad W_ij|: on a lattice the
// pairs' midpoints average to the wall's surface, so a hydrostatic
// layer gets the pressure at its base (its own p_i is that of half a spacing up or more).
//
// Each moving particle i near a wall takes the traction over its share of the wall's
// area: with g_i = sum_j V_j grad_i W_ij over the wall particles j (the gradient of the
// wall's volume fraction, pointing into the wall), the area per unit volume is |g_i| /
// phi0 and the wall's normal -g_i/|g_i|. phi0 = sum over the rows of a flat lattice of
// dp |g| (about 1/2: the volume fraction's jump on the fluid side) makes the total force
// on a flat bed exactly tau_b times its area at every dp. The friction acts against the
// particle's slip along the wall, u_t, with its direction regularised below slip_speed
// s: u_t / sqrt(|u_t|^2 + s^2) (a particle held by friction creeps at about s).
//
// The static bed's surface is the same law, gathered apart (static sediment instead of
// boundary particles), with the sliding material's own friction angle (Material::
// surface_tan_phi; the walls' where it has none): a flow over an erodible bed shears at
// its own base, so the traction it puts on the bed is at most (1 - lambda) sigma_n
// tan(phi) of the flow (Iverson 2012's entrainment balance), whatever the spacing. The
// reaction of that traction is the shear the erosion criterion loads the bed with
// (physics/erosion_by_stress.hpp).
#pragma once

#include "config/case_config.hpp"
#include "core/kernel.hpp"
#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace df {

// phi0 for this kernel and spacing: moving particles in rows z = (m + 1/2) dp above a
// flat wall lattice filling z < 0 (its rows at -(l + 1/2) dp), dimensionless.
template <int D>
Real friction_normaliser(const WendlandC2<D>& kernel, Real dp) {
  const Real support = kernel.support();
  const int reach = static_cast<int>(std::ceil(support / dp)) + 1;
  const Real cell = std::pow(dp, D);  // V_j
  Real phi0 = 0;
  for (int m = 0; m <= reach; ++m) {
    const Real z = (m + 0.5) * dp;
    Real gz = 0;
    for (int l = 0; l <= reach; ++l) {
      const Real dz = z + (l + 0.5) * dp;  // x_i - x_j along the normal
      for (int a = -reach; a <= reach; ++a) {
        for (int b = (D == 3 ? -reach : 0); b <= (D == 3 ? reach : 0); ++b) {
          const Real r = std::sqrt(dz * dz + (a * dp) * (a * dp) + (b * dp) * (b * dp));
          gz += cell * kernel.gradient_factor(r) * dz;
        }
      }
    }
    phi0 += dp * std::abs(gz);
  }
  return phi0;
}

struct BasalFriction {
  bool on = false;
  Real tan_phi = 0;
  Real slip_speed2 = 1e-4;  // s^2
  Real inv_phi0 = 0;
  Real g_over_xi = 0;      // |g| / xi of the Voellmy resistance, 0 without
  Real bed_g_over_xi = 0;  // the static bed's surface's: the walls', or 0 (walls.bed_turbulence: false)

  BasalFriction() = default;
  template <int D>
  BasalFriction(const WallConfig& w, const WendlandC2<D>& kernel, Real dp, Real gravity)
      : on(w.slip == WallSlip::Coulomb),
        tan_phi(std::tan(w.friction_angle * std::numbers::pi_v<Real> / 180.0)),
        slip_speed2(w.slip_speed * w.slip_speed),
        inv_phi0(on ? 1.0 / friction_normaliser(kernel, dp) : 0.0),
        g_over_xi(on && w.turbulence > 0 ? gravity / w.turbulence : 0.0),
        bed_g_over_xi(w.bed_turbulence ? g_over_xi : 0.0) {}

  // What a particle gathers over its wall neighbours j for the friction.
  template <int D>
  struct Wall {
    Vec<D> g = Vec<D>::Zero();  // sum V_j grad W_ij: area and normal
    Real weight = 0;            // sum V_j |grad W_ij|
    Real pressure = 0;          // sum V_j |grad W_ij| (p_i + p_j) / 2

    void add(Real V_j, const Vec<D>& grad, Real p_i, Real p_j) {
      g += V_j * grad;
      const Real w = V_j * grad.norm();
      weight += w;
      pressure += 0.5 * w * (p_i + p_j);
    }
  };

  // sigma_n, the normal stress on the wall under the particle, not below 0.
  template <int D>
  static Real normal_stress(const Wall<D>& wall) {
    return wall.weight > 0 ? std::max<Real>(0.0, wall.pressure / wall.weight) : 0.0;
  }

  // The normal force of a moving particle of volume V on the wall: sigma_n times its share
  // of the wall's area.
  template <int D>
  Real normal_force(const Wall<D>& wall, Real V) const {
    return normal_stress(wall) * wall.g.norm() * inv_phi0 * V;
  }

  // The friction's acceleration of a moving particle with its wall sums, velocity v
  // relative to the wall, pore-pressure ratio lambda, density rho, and the surface's
  // friction coefficient tan_phi_surface and Voellmy coefficient g_over_xi_surface (the
  // walls' tan_phi and g_over_xi, or a static bed's surface's). Where the particle's
  // pore pressure evolves, its effective pressure sigma_eff >= 0 stands in for (1 - lambda)
  // sigma_n: the grains' share of the wall's normal stress is min(sigma', sigma_n), linear
  // in the smooth sigma' (lambda = 1 - sigma'/p with the particle's noisy p would bias it).
  // sigma_eff < 0: use lambda. speed2 >= 0: |U|^2 of Voellmy's term (the column's
  // depth-averaged speed), < 0: the particle's own slip. Zero away from walls.
  template <int D>
  Vec<D> acceleration(const Wall<D>& wall, const Vec<D>& v, Real lambda, Real rho, Real tan_phi_surface,
                      Real g_over_xi_surface, Real sigma_eff, Real speed2 = -1) const {
    const Real area = wall.g.norm();  // wall area per unit volume, times phi0
    if (area <= 0 || wall.weight <= 0) return Vec<D>::Zero();
    const Vec<D> n = -wall.g / area;  // out of the wall
    const Vec<D> slip = v - v.dot(n) * n;
    const Real sigma = normal_stress(wall);  // sigma_n
    const Real effective = sigma_eff >= 0 ? std::min(sigma_eff, sigma) : (1.0 - lambda) * sigma;
    const Real slip2 = slip.squaredNorm();
    const Real traction = effective * tan_phi_surface + rho * g_over_xi_surface * (speed2 >= 0 ? speed2 : slip2);  // tau_b
    return -(traction * area * inv_phi0 / rho) / std::sqrt(slip2 + slip_speed2) * slip;
  }
};

}  // namespace df
