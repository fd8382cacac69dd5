// SPH operators gathered over a particle's neighbours, shared by the time step and
// the tests.
#pragma once

#include "core/cell_grid.hpp"
#include "core/kernel.hpp"
#include "core/neighbour_batch.hpp"
#include "core/particles.hpp"
#include "physics/pair_terms.hpp"

#include <cmath>
#include <vector>

namespace df {

template <int D>
struct VelocityGradient {
  Mat<D> L = Mat<D>::Zero();  // (grad u)_ab = du_a / dx_b
  int fluid_neighbours = 0;   // debris (fluid) particles in the support, for (3.9)
};

// grad u_i = sum_j V_j (u_j - u_i) (x) grad_i W_ij, with V_j = m_j / rho_j (P.inv_rho must
// hold 1 / rho).
// `neighbours` is a CellGrid or a NeighbourList (anything with for_each_neighbour);
// u(j) gives the velocity particle j shows (its own, or a wall's no-slip velocity).
// A neighbour with u_j - u_i exactly 0 (walls around a particle at rest, a free-slip wall)
// adds exactly 0 and is passed over before its kernel is evaluated.
template <int D, class Neighbours, class Velocity>
VelocityGradient<D> velocity_gradient(std::size_t i, const Particles<D>& P, const Neighbours& grid,
                                      const WendlandC2<D>& kernel, Velocity&& u) {
  // the sum in D*D scalars, not an Eigen matrix: a matrix accumulator lives in memory, and
  // its packet stores and loads, which straddle its columns, stall on store forwarding
  Real L[D][D] = {};
  int fluid_neighbours = 0;
  const Vec<D> vi = P.v[i];
  const auto add = [&](std::size_t j, const Vec<D>& u_ji, const Vec<D>& grad) {
    const Real V_j = P.mass[j] * P.inv_rho[j];
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) L[a][b] += (V_j * u_ji[a]) * grad[b];
  };
  if constexpr (GathersBatches<Neighbours, D>) {
    // a NeighbourList: the neighbours in a batch, the kernel factors in one vectorised loop
    // (the velocities first: where every neighbour shows i's own velocity, as in a bed or
    // a hopper at rest, no kernel is evaluated)
    static thread_local NeighbourBatch<D> batch;
    static thread_local std::vector<Vec<D>> u_ji;
    grid.gather(i, P.x, batch);
    if (u_ji.size() < batch.j.size()) u_ji.resize(batch.j.size());
    bool any_moved = false;
    for (std::size_t k = 0; k < batch.n; ++k) {
      const std::size_t j = batch.j[k];
      fluid_neighbours += P.phase[j] == Phase::Fluid;
      u_ji[k] = u(j) - vi;
      any_moved = any_moved || !(u_ji[k].array() == 0).all();
    }
    if (any_moved) {
      batch.gradient_factors(kernel);
      for (std::size_t k = 0; k < batch.n; ++k) {
        if ((u_ji[k].array() == 0).all()) continue;
        Vec<D> grad;
        for (int a = 0; a < D; ++a) grad[a] = batch.F[k] * batch.r[a][k];
        add(batch.j[k], u_ji[k], grad);
      }
    }
  } else {
    grid.for_each_neighbour(i, P.x, [&](std::size_t j, const Vec<D>& r, Real r2) {
      fluid_neighbours += P.phase[j] == Phase::Fluid;
      const Vec<D> u_ji = u(j) - vi;
      if ((u_ji.array() == 0).all()) return;
      add(j, u_ji, Vec<D>(kernel.gradient_factor(std::sqrt(r2)) * r));
    });
  }
  VelocityGradient<D> out;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) out.L(a, b) = L[a][b];
  out.fluid_neighbours = fluid_neighbours;
  return out;
}

template <int D, class Neighbours>
VelocityGradient<D> velocity_gradient(std::size_t i, const Particles<D>& P, const Neighbours& grid,
                                      const WendlandC2<D>& kernel) {
  return velocity_gradient(i, P, grid, kernel, [&](std::size_t j) -> const Vec<D>& { return P.v[j]; });
}

// fn(j, r, W_ij) for the neighbours j of i: over a NeighbourList in a batch, with the
// kernel's values in one vectorised loop (the same values as one at a time)
template <int D, class Neighbours, class Fn>
void for_each_weighted(std::size_t i, const Particles<D>& P, const Neighbours& grid, const WendlandC2<D>& kernel,
                       Fn&& fn) {
  if constexpr (GathersBatches<Neighbours, D>) {
    static thread_local NeighbourBatch<D> batch;
    grid.gather(i, P.x, batch);
    batch.values(kernel);
    for (std::size_t k = 0; k < batch.n; ++k) {
      Vec<D> r;
      for (int a = 0; a < D; ++a) r[a] = batch.r[a][k];
      fn(batch.j[k], r, batch.W[k]);
    }
  } else {
    grid.for_each_neighbour(i, P.x,
                            [&](std::size_t j, const Vec<D>& r, Real r2) { fn(j, r, kernel.value(std::sqrt(r2))); });
  }
}

// Pressure of a wall particle extrapolated from the moving particles around it (Adami,
// Hu & Adams 2012, fixed wall): sum_f W_wf [p_f + rho_f g . (x_w - x_f)] / sum_f W_wf,
// not below zero (a wall never pulls fluid in); `none` where no moving particle is near.
template <int D, class Neighbours>
Real wall_pressure(std::size_t i, const Particles<D>& P, const Neighbours& grid, const WendlandC2<D>& kernel,
                   const Vec<D>& g, Real none = 0) {
  Real sum = 0, weight = 0;
  for_each_weighted(i, P, grid, kernel, [&](std::size_t j, const Vec<D>& r, Real w) {
    if (!moves(P.phase[j])) return;
    sum += w * (P.p[j] + P.rho[j] * g.dot(r));  // r = x_w - x_f
    weight += w;
  });
  return weight > 0 ? std::max(sum / weight, Real{0}) : none;
}

// No-slip velocity of a wall particle for the viscous terms (Adami, Hu & Adams 2012):
// minus the kernel average of the velocities of the moving particles around it, so
// that velocity interpolated at the wall is zero. Zero where no moving particle is
// near.
template <int D, class Neighbours>
Vec<D> wall_velocity(std::size_t i, const Particles<D>& P, const Neighbours& grid, const WendlandC2<D>& kernel) {
  Vec<D> sum = Vec<D>::Zero();
  Real weight = 0;
  for_each_weighted(i, P, grid, kernel, [&](std::size_t j, const Vec<D>&, Real w) {
    if (!moves(P.phase[j])) return;
    sum += w * P.v[j];
    weight += w;
  });
  return weight > 0 ? Vec<D>(-sum / weight) : Vec<D>::Zero();
}

}  // namespace df
