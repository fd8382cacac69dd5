// The time integrators of the step: the paper's Verlet scheme and the symplectic
// predictor-corrector, as updates of the particles from their rates.
#pragma once

#include "core/domain.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "physics/material.hpp"

#include <algorithm>
#include <vector>

namespace df {

// Sets particle i's new density; false for a wall (boundary, static bed), which evolves
// only its density and never below rho_0 (so it never pulls fluid in), true for a
// particle that then moves.
template <int D>
inline bool set_density(Particles<D>& P, const std::vector<Material>& materials, std::size_t i, Real rho_new) {
  if (!moves(P.phase[i])) {
    P.rho[i] = std::max(rho_new, materials[P.material[i]].eos.rho0());
    return false;
  }
  P.rho[i] = rho_new;
  return true;
}

// Verlet: v^{n+1} = v^{n-1} + 2 dt F^n, x^{n+1} = x^n + dt v^n + dt^2 F^n / 2, the same
// for density; with `euler` (every verlet_steps steps, and the first) an Euler step
// v^{n+1} = v^n + dt F^n decouples the two chains. Walls evolve only their density,
// which may not fall below rho_0 (so they never pull fluid in).
template <int D>
void verlet_update(Particles<D>& P, const std::vector<Material>& materials, const Domain<D>& dom, Real dt, bool euler) {
  const Real two_dt = 2.0 * dt, half_dt2 = 0.5 * dt * dt;
  const bool track = !P.disp.empty();  // the bed's displacements (OptionalFields::bed_reference)
  for_each_particle(P.size(), [&](std::size_t i) {
    const Real rho_new = euler ? P.rho[i] + dt * P.drho[i] : P.rho_prev[i] + two_dt * P.drho[i];
    P.rho_prev[i] = P.rho[i];
    if (!set_density(P, materials, i, rho_new)) return;
    const Vec<D> a = P.acc[i];
    const Vec<D> v_new = euler ? Vec<D>(P.v[i] + dt * a) : Vec<D>(P.v_prev[i] + two_dt * a);
    const Vec<D> step = dt * P.v[i] + half_dt2 * a;
    P.x[i] += step;
    if (track) P.disp[i] += step;
    dom.wrap(P.x[i]);
    P.v_prev[i] = P.v[i];
    P.v[i] = v_new;
  });
}

// Symplectic predictor: x, v, rho to t^{n+1/2} with the rates at t^n; x^n, v^n and
// rho^n are kept in x_start, v_prev and rho_prev for the corrector.
template <int D>
void symplectic_predict(Particles<D>& P, const std::vector<Material>& materials, Real dt) {
  const Real half = 0.5 * dt;
  for_each_particle(P.size(), [&](std::size_t i) {
    P.rho_prev[i] = P.rho[i];
    P.x_start[i] = P.x[i];
    P.v_prev[i] = P.v[i];
    const Real rho_half = P.rho[i] + half * P.drho[i];
    if (!set_density(P, materials, i, rho_half)) return;
    P.x[i] += half * P.v[i];
    P.v[i] += half * P.acc[i];
  });
}

// Symplectic corrector: v^{n+1} = v^n + dt F^{n+1/2}, x^{n+1} = x^n + dt (v^n + v^{n+1})/2,
// rho^{n+1} = rho^n + dt R^{n+1/2}.
template <int D>
void symplectic_correct(Particles<D>& P, const std::vector<Material>& materials, const Domain<D>& dom, Real dt) {
  const bool track = !P.disp.empty();  // the bed's displacements (OptionalFields::bed_reference)
  for_each_particle(P.size(), [&](std::size_t i) {
    const Real rho_new = P.rho_prev[i] + dt * P.drho[i];
    if (!set_density(P, materials, i, rho_new)) return;
    const Vec<D> v_new = P.v_prev[i] + dt * P.acc[i];
    const Vec<D> step = 0.5 * dt * (P.v_prev[i] + v_new);
    P.x[i] = P.x_start[i] + step;
    if (track) P.disp[i] += step;
    dom.wrap(P.x[i]);
    P.v[i] = v_new;
  });
}

// Leapfrog kick: v^{n+1/2} = v^{n-1/2} + dt F^n, the rates at x^n, rho^n with the
// velocities v^{n-1/2} (so the viscous terms are explicit Euler, stable to the viscous
// limit; the pressure term is the symplectic leapfrog's).
template <int D>
void leapfrog_kick(Particles<D>& P, Real dt) {
  for_each_particle(P.size(), [&](std::size_t i) {
    if (moves(P.phase[i])) P.v[i] += dt * P.acc[i];
  });
}

// Leapfrog drift: rho^{n+1} = rho^n + dt R, R the density rate with the kicked velocities
// v^{n+1/2} (advanced like a position, as a symplectic scheme must: a density rate taken
// with v^{n-1/2} grows every acoustic mode), and x^{n+1} = x^n + dt v^{n+1/2}. Walls
// evolve only their density, not below rho_0.
template <int D>
void leapfrog_drift(Particles<D>& P, const std::vector<Material>& materials, const Domain<D>& dom, Real dt) {
  const bool track = !P.disp.empty();  // the bed's displacements (OptionalFields::bed_reference)
  for_each_particle(P.size(), [&](std::size_t i) {
    const Real rho_new = P.rho[i] + dt * P.drho[i];
    if (!set_density(P, materials, i, rho_new)) return;
    const Vec<D> step = dt * P.v[i];
    P.x[i] += step;
    if (track) P.disp[i] += step;
    dom.wrap(P.x[i]);
  });
}

}  // namespace df
