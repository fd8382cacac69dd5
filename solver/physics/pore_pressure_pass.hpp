// The debris's evolving pore pressure over one step (rheology/pore_pressure.hpp): the
// flow depth h of each column (the volume of moving material per unit area, in columns
// `column` wide along x, and y in 3-D), then sigma' and m of every moving particle of a
// material with pore_pressure, by an explicit step of dt with its speed, pressure and
// column depth, and the share b of the column's base that drains (1 - B of the static bed
// in the column, volume-weighted; 0 on the flume's floor: rheology/pore_pressure.hpp,
// rates). The column sums run in particle order on one thread, so the result does not
// depend on the thread count.
#pragma once

#include "core/domain.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "physics/flow_columns.hpp"
#include "physics/material.hpp"
#include "rheology/pore_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace df {

template <int D>
void pore_pressure_pass(Particles<D>& P, const std::vector<Material>& materials, const Domain<D>& domain, Real dp,
                        Real dt, std::vector<Real>& depth) {
  std::vector<Real> drains;  // 1 - B of each material, as a static bed (base_drainage)
  for (const Material& m : materials) drains.push_back(pore::base_drainage(m.load_transfer()));
  for (std::size_t k = 0; k < materials.size(); ++k) {
    if (!materials[k].pore) continue;
    const PorePressureConfig& c = *materials[k].pore;
    const FlowColumns<D> cols(domain, c.column);
    depth.assign(cols.size(), 0.0);
    // each column's static bed volume, and its volume times 1 - B, then divided: b
    std::vector<Real> bed(cols.size(), 0.0), b(cols.size(), 0.0);
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (moves(P.phase[i])) depth[cols.of(P.x[i])] += P.mass[i] / P.rho[i];
      if (P.phase[i] == Phase::SedimentStatic) {
        const std::size_t col = cols.of(P.x[i]);
        const Real V = P.mass[i] / P.rho[i];
        bed[col] += V;
        b[col] += V * drains[P.material[i]];
      }
    }
    for (Real& d : depth) d /= cols.area();
    for (std::size_t col = 0; col < b.size(); ++col) b[col] = bed[col] > 0 ? b[col] / bed[col] : 0.0;
    for_each_particle(P.size(), [&](std::size_t i) {
      if (P.material[i] != k || !moves(P.phase[i])) return;
      const std::size_t col = cols.of(P.x[i]);
      const Real h = std::max(depth[col], dp);
      const Real p = std::max<Real>(P.p[i], 0.0);
      const pore::Rates r =
          pore::rates(c, P.sigma_eff[i], P.solid_frac[i], p, P.rho[i], P.v[i].norm(), h, P.coarse[i], b[col]);
      // only sigma' >= 0 is held: a dip of p (noise, the free surface) must not cut it for
      // good; the ratio 1 - sigma'/p is clamped to [0, 1] where it is used
      P.sigma_eff[i] = std::max<Real>(P.sigma_eff[i] + dt * r.sigma, 0.0);
      P.solid_frac[i] = std::clamp<Real>(P.solid_frac[i] + dt * r.m, 0.3, 0.8);
    });
  }
}

// The initial state: pore fluid hydrostatic (sigma' drained), m = m0 (George & Iverson
// 2014, Table 2: the released debris had hydrostatic pore pressure).
template <int D>
void initial_pore_pressure(Particles<D>& P, const std::vector<Material>& materials) {
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Material& m = materials[P.material[i]];
    if (!m.pore || P.phase[i] == Phase::Boundary) continue;
    P.sigma_eff[i] = pore::drained(*m.pore, P.p[i], P.rho[i]);
    P.solid_frac[i] = m.pore->solid_fraction;
    P.coarse[i] = m.pore->segregates() ? m.pore->coarse_fraction : 0.0;  // sorting g: 0, mixed
  }
}

}  // namespace df
