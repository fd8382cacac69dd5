// Grain-size segregation in the debris (pore_pressure.segregation > 0; docs/model.md,
// "Segregation"): the coarse grains rise to the surface of a shearing flow, where it is
// fastest, so they travel ahead of the mixture and gather at the front (Gray & Kokelaar
// 2010, J. Fluid Mech. 652: 105-137; as D-Claw carries it). Each particle is a parcel
// of the mixture with a coarse fraction chi; the coarse grains move through the parcels
// with the flux
//
//   F = beta chi (1 - chi) u,    dchi/dt = -div F,
//
// beta in [0, 1] the shape of the velocity profile (0 plug flow, 1 simple shear), u the
// parcel's velocity relative to the bed. Between two parcels the coarse grains of the
// one upstream swap places with the fines of the one downstream: with
//   s_ij = 2 beta (m_j / rho_ij) ((u_i + u_j)/2) . (-grad_i W_ij)   (> 0: i downstream of j),
//   dchi_i/dt = sum_j [ max(s_ij, 0) chi_j (1 - chi_i) + min(s_ij, 0) chi_i (1 - chi_j) ],
// (rho_ij the pair's mean density) the SPH divergence of F with chi (1 - chi) taken
// upwind: m_i s_ij = -m_j s_ji, so the exchanges are antisymmetric (sum m chi is kept), nothing enters a parcel that is all coarse or leaves one
// that has none, so chi stays in [0, 1]; where chi is uniform the sum is zero inside the
// flow, and at the front, where no parcel takes the flux on, the coarse grains gather
// while the tail loses them. The coarse fraction raises the permeability
// (rheology/pore_pressure.hpp), so the front drains.
#pragma once

#include "core/kernel.hpp"
#include "core/neighbour_list.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "physics/material.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace df {

template <int D>
void segregation_pass(Particles<D>& P, const NeighbourList<D>& nlist, const WendlandC2<D>& kernel,
                      const std::vector<Material>& materials, Real dt, std::vector<Real>& rate) {
  const std::size_t n = P.size();
  rate.assign(n, 0.0);
  const auto beta_of = [&](std::size_t i) -> Real {
    const Material& m = materials[P.material[i]];
    return moves(P.phase[i]) && m.segregates() ? m.pore->segregation : 0.0;
  };
  for_each_particle(n, [&](std::size_t i) {
    const Real beta = beta_of(i);
    if (beta <= 0) return;
    const Real chi_i = P.coarse[i];
    Real r = 0;
    nlist.for_each_neighbour(i, P.x, [&](std::size_t j, const Vec<D>& x_ij, Real r2) {
      if (P.material[j] != P.material[i] || !moves(P.phase[j])) return;
      const Real chi_j = P.coarse[j];
      const Real V_j = 2.0 * P.mass[j] / (P.rho[i] + P.rho[j]);  // m_j / rho_ij: sum m chi is kept exactly
      const Real s_ij = -beta * V_j * (P.v[i] + P.v[j]).dot(kernel.gradient_factor(std::sqrt(r2)) * x_ij);
      r += s_ij > 0 ? s_ij * chi_j * (1.0 - chi_i) : s_ij * chi_i * (1.0 - chi_j);
    });
    rate[i] = r;
  });
  for_each_particle(n, [&](std::size_t i) {
    if (rate[i] != 0) P.coarse[i] = std::clamp<Real>(P.coarse[i] + dt * rate[i], 0.0, 1.0);
  });
}

}  // namespace df
