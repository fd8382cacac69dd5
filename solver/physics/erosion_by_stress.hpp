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
// Erosion at a rate (phase_change.criterion: rate; docs/model.md, "Erosion at a rate"):
// the same column balance, taken at the bed's eroded surface s (d = 0), decides whether the
// surface erodes, and Iverson's (2012) jump condition for the momentum across it how fast:
// the bed mass entrained per unit area and time, rho_b E, is brought from rest to the
// flow's slip speed du by the excess of the flow's traction over the bed's strength,
//   E = (tau(0) - tau_s(0)) / (rho_b du),   tau_s(0) = a (sigma(0) - p_w) + k,
// du the slip speed of the particles bearing on the column (weighted by their traction).
// In one step the surface falls by E dt, but never below d*, the depth the balance fails
// to now (tau(d) = tau_s(d); the slab an overload with no slip fails at once: the stress
// criterion's limit), and as there only once the column has been overloaded for
// failure_time. s starts at the bed's top and is each column's state (checkpointed); a
// static particle is mobilised once s reaches its centre, so the eroded depth is E
// integrated in time, within dp/2, at any dp (the stress criterion fails only layers
// whose centre lies within d*: none where d* < dp/2). A deposit that rises more than
// dp/2 above s becomes the new surface.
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
#include <utility>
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
    sum_columns(P, grid, bed_force, g, dp);
    const std::size_t n = grid.cells();
    deepest_.assign(n, kLow);
    fails_.assign(n, 0);
    out.assign(P.size(), 0);
    const std::vector<Real>& z0 = grid.initial_height();
    // the deepest failing depth of each column
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.phase[i] != Phase::SedimentStatic || cell_[i] < 0) continue;
      const auto c = static_cast<std::size_t>(cell_[i]);
      const Real d = top_[c] - P.x[i][D - 1];
      const Real area = grid.footprint(cell_[i]);  // the column's bed area
      const Material& m = materials[P.material[i]];
      const Real rho_b = m.eos.rho0();
      const Real sigma = force_[c][D - 1] / area + rho_b * g_n_ * d;
      const Real sigma0 = rho_b * g_n_ * std::max<Real>(z0[c] - P.x[i][D - 1], 0.0);
      const Real p_w = m.load_transfer() * std::max<Real>(sigma - sigma0, 0.0);
      Vec<D> shear = force_[c] / area + rho_b * d * g_t_;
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

  // The rate criterion: out[i] = 1 for each static bed particle whose centre the eroded
  // surface of its column has reached in this step of dt. A surface moves once its column
  // has been overloaded at the surface for failure_time (`overloaded`: as fail()'s, each
  // static particle's time in an overloaded column; the column's is its oldest particle's).
  template <class Columns>
  void erode(const Particles<D>& P, const std::vector<Material>& materials, const Columns& grid,
             const std::vector<Vec<D>>& bed_force, const Vec<D>& g, Real dp, Real dt, Real failure_time,
             std::vector<Real>& overloaded, std::vector<std::uint8_t>& out) {
    sum_columns(P, grid, bed_force, g, dp);
    const std::size_t n = grid.cells();
    if (surface_.size() != n) surface_.assign(n, kNaN);
    step_.assign(n, 0);
    clock_.assign(n, 0);
    out.assign(P.size(), 0);
    const std::vector<Real>& z0 = grid.initial_height();
    for (std::size_t c = 0; c < n; ++c) {
      if (top_material_[c] < 0) continue;  // no static bed left in it
      Real& s = surface_[c];
      if (!(s + 0.5 * dp >= top_[c])) s = top_[c];  // the start, or a deposit above the surface
      const Material& m = materials[static_cast<std::size_t>(top_material_[c])];
      const Real rho_b = m.eos.rho0();
      const Real area = grid.footprint(static_cast<int>(c));
      const Real sigma = std::max<Real>(force_[c][D - 1] / area, 0.0);  // sigma(0): the flow's load
      const Real sigma0 = rho_b * g_n_ * std::max<Real>(z0[c] - s, 0.0);  // the overburden s had at the start
      const Real effective = sigma - m.load_transfer() * std::max<Real>(sigma - sigma0, 0.0);
      Vec<D> shear = force_[c] / area;
      shear[D - 1] = 0;
      const Real strength = m.yield_stress(effective, 0.0, false);
      const Real excess = shear.norm() - strength;  // tau(0) - tau_s(0)
      if (excess <= 0) continue;
      // d*: below s the shear grows by at most rho_b |g_t| a metre, the strength by its
      // slope in sigma' times rho_b g_n (Drucker-Prager's a: linear)
      const Real growth = (m.yield_stress(effective + rho_b * g_n_, 0.0, false) - strength) - rho_b * g_t_.norm();
      const Real d_star = growth > 0 ? excess / growth : std::numeric_limits<Real>::infinity();
      const Real du = bearing_[c] > 0 ? slip_[c] / bearing_[c] : 0.0;
      const Real rate_step = du > 0 ? excess * dt / (rho_b * du) : d_star;  // E dt
      step_[c] = std::max<Real>(std::min(rate_step, d_star), std::numeric_limits<Real>::min());
    }
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.phase[i] != Phase::SedimentStatic || cell_[i] < 0) continue;
      const auto c = static_cast<std::size_t>(cell_[i]);
      overloaded[i] = step_[c] > 0 ? overloaded[i] + dt : 0;
      clock_[c] = std::max(clock_[c], overloaded[i]);
    }
    for (std::size_t c = 0; c < n; ++c)
      if (step_[c] > 0 && clock_[c] >= failure_time) surface_[c] -= step_[c];
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.phase[i] != Phase::SedimentStatic || cell_[i] < 0) continue;
      if (P.x[i][D - 1] >= surface_[static_cast<std::size_t>(cell_[i])]) out[i] = 1;
    }
  }

  // Each column's eroded surface (the rate criterion's state: NaN where not yet set).
  const std::vector<Real>& surface() const { return surface_; }
  void set_surface(std::vector<Real> s) { surface_ = std::move(s); }

  // Whether particle i (of the last fail()) lies in one of the bed's columns.
  bool judged(std::size_t i) const { return cell_[i] >= 0; }

 private:
  static constexpr Real kLow = std::numeric_limits<Real>::lowest();
  static constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

  // Per column: the top of its static bed and that particle's material, the force the
  // moving particles put on it, and their traction-weighted slip (sum |F_t| |v_t|, sum |F_t|);
  // gravity into the bed and along it.
  template <class Columns>
  void sum_columns(const Particles<D>& P, const Columns& grid, const std::vector<Vec<D>>& bed_force, const Vec<D>& g,
                   Real dp) {
    g_n_ = -g[D - 1];
    g_t_ = g;
    g_t_[D - 1] = 0;
    const std::size_t n = grid.cells();
    top_.assign(n, kLow);
    top_material_.assign(n, -1);
    force_.assign(n, Vec<D>::Zero());
    slip_.assign(n, 0);
    bearing_.assign(n, 0);
    cell_.resize(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) {
      const Phase ph = P.phase[i];
      cell_[i] = ph == Phase::Boundary ? -1 : grid.cell_of(P.x[i]);
      if (cell_[i] < 0) continue;
      const auto c = static_cast<std::size_t>(cell_[i]);
      if (ph == Phase::SedimentStatic && P.x[i][D - 1] + 0.5 * dp > top_[c]) {
        top_[c] = P.x[i][D - 1] + 0.5 * dp;
        top_material_[c] = static_cast<int>(P.material[i]);
      }
      force_[c] += bed_force[i];
      Vec<D> f_t = bed_force[i], v_t = P.v[i];
      f_t[D - 1] = 0;
      v_t[D - 1] = 0;
      const Real w = f_t.norm();
      bearing_[c] += w;
      slip_[c] += w * v_t.norm();
    }
  }

  Real g_n_ = 0;                 // gravity into the bed
  Vec<D> g_t_ = Vec<D>::Zero();  // and along it
  std::vector<Real> top_, deepest_, slip_, bearing_, surface_, step_, clock_;
  std::vector<int> top_material_;
  std::vector<Vec<D>> force_;
  std::vector<int> cell_;
  std::vector<std::uint8_t> fails_;
};

}  // namespace df
