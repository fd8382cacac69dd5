// Erosion decided by stress (phase_change.criterion: stress; docs/model.md, "Erosion"):
// an infinite-slope balance in each column of the bed grid (bed-aligned coordinates: x,
// and y in 3-D, along the bed, z normal to it). At depth d below the top of a column's
// static bed, the shear and normal stress on the bed-parallel plane are
//   tau(d)   = | T / A + rho_b g_t d |   T: the friction's reaction of the moving particles
//                                          over the column on its static bed (ForceSettings::
//                                          bed_force; physics/basal_friction.hpp)
//   sigma(d) = N / A + rho_b g_n d       N: the normal force of the same particles on it
//                                          (the normal stress the friction was computed with)
// with A the column's bed area (BedGrid::footprint: less than the cell's where the bed
// ends inside it), rho_b the bed's density, g_t and g_n gravity along and into
// the bed. The pressure of the flow on the bed's particles is left out of T: on a flat bed
// its tangential part is the lattice's bumps (it grows with dp and, at dp 0.1 in the
// flume, failed a dry bed under the front that no stress balance fails). The bed's pore water takes the share B (Material::load_transfer) of the load
// added since the start: p_w = B max(0, sigma(d) - sigma_0(d)), sigma_0 = rho_b g_n
// (z_0 - z) below the initial top z_0 (undrained loading). The bed fails at depth d where
//   tau(d) > a (sigma(d) - p_w) + k,
// its unsoftened Drucker-Prager strength (3.4)-(3.5) on the effective stress, and every
// static particle at or above the column's deepest failing depth is overloaded. A column
// fails when one of its particles has been overloaded for failure_time (a filter: longer
// than the sound's crossing time, so acoustic spikes fail nothing); then everything
// overloaded in it at that moment is mobilised together, the slab above the deepest
// failing plane (the infinite-slope picture). No viscosity enters: mu_max is the flow
// law's numerical cap and nothing else.
//
// The column sums run in particle order on one thread, so the result does not depend on
// the thread count.
#pragma once

#include "core/particles.hpp"
#include "physics/material.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace df {

template <int D>
class ErosionByStress {
 public:
  // out[i] = 1 for each static bed particle that fails in this step of dt; `overloaded`
  // is each particle's time overloaded (Particles::at_rest of a static particle), updated.
  // `grid` gives the columns (diagnostics/bed_grid.hpp's BedGrid: cells(), cell_of(x),
  // footprint(k), initial_height()).
  template <class Columns>
  void fail(const Particles<D>& P, const std::vector<Material>& materials, const Columns& grid,
            const std::vector<Vec<D>>& bed_force, const Vec<D>& g, Real dp, Real dt, Real failure_time,
            std::vector<Real>& overloaded, std::vector<std::uint8_t>& out) {
    const std::size_t n = grid.cells();
    constexpr Real kLow = std::numeric_limits<Real>::lowest();
    top_.assign(n, kLow);
    deepest_.assign(n, kLow);
    force_.assign(n, Vec<D>::Zero());
    fails_.assign(n, 0);
    cell_.resize(P.size());
    out.assign(P.size(), 0);
    const Real g_n = -g[D - 1];  // into the bed
    Vec<D> g_t = g;
    g_t[D - 1] = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const Phase ph = P.phase[i];
      cell_[i] = ph == Phase::Boundary ? -1 : grid.cell_of(P.x[i]);
      if (cell_[i] < 0) continue;
      const auto c = static_cast<std::size_t>(cell_[i]);
      if (ph == Phase::SedimentStatic) top_[c] = std::max(top_[c], P.x[i][D - 1] + 0.5 * dp);
      force_[c] += bed_force[i];
    }
    const std::vector<Real>& z0 = grid.initial_height();
    // the deepest failing depth of each column
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.phase[i] != Phase::SedimentStatic || cell_[i] < 0) continue;
      const auto c = static_cast<std::size_t>(cell_[i]);
      const Real d = top_[c] - P.x[i][D - 1];
      const Real area = grid.footprint(cell_[i]);  // the column's bed area
      const Material& m = materials[P.material[i]];
      const Real rho_b = m.eos.rho0();
      const Real sigma = force_[c][D - 1] / area + rho_b * g_n * d;
      const Real sigma0 = rho_b * g_n * std::max<Real>(z0[c] - P.x[i][D - 1], 0.0);
      const Real p_w = m.load_transfer() * std::max<Real>(sigma - sigma0, 0.0);
      Vec<D> shear = force_[c] / area + rho_b * d * g_t;
      shear[D - 1] = 0;
      if (shear.norm() > m.yield_stress(sigma - p_w, 0.0, false)) deepest_[c] = std::max(deepest_[c], d);
    }
    // the overload clocks of what lies above it, and the columns that fail
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.phase[i] != Phase::SedimentStatic || cell_[i] < 0) continue;
      const auto c = static_cast<std::size_t>(cell_[i]);
      const bool over = top_[c] - P.x[i][D - 1] <= deepest_[c];
      overloaded[i] = over ? overloaded[i] + dt : 0;
      out[i] = over ? 1 : 0;
      if (over && overloaded[i] >= failure_time) fails_[c] = 1;
    }
    for (std::size_t i = 0; i < P.size(); ++i)
      if (out[i] && !fails_[static_cast<std::size_t>(cell_[i])]) out[i] = 0;
  }

  // Whether particle i (of the last fail()) lies in one of the bed's columns.
  bool judged(std::size_t i) const { return cell_[i] >= 0; }

 private:
  std::vector<Real> top_, deepest_;
  std::vector<Vec<D>> force_;
  std::vector<int> cell_;
  std::vector<std::uint8_t> fails_;
};

}  // namespace df
