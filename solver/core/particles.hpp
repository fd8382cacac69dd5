// Particles as a structure of arrays: one contiguous std::vector per field.
//
// State fields persist from step to step (they are permuted when particles are sorted,
// compacted when particles leave, and written to checkpoints). Derived fields are
// recomputed every step from the state and are only resized.
#pragma once

#include "core/types.hpp"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <type_traits>
#include <vector>

namespace df {

// Fields that only some runs use (setup/initial_state.hpp's optional_fields() says which a
// case needs; all by default). resize_derived() leaves the derived ones a run does not
// use empty, drop_unused_state() the state ones (which checkpoints then hold empty).
struct OptionalFields {
  bool tau = true;        // the stress-tensor viscous operator
  bool x_start = true;    // the symplectic scheme
  bool v_wall = true;     // no-slip viscous walls
  bool rheology = true;   // a viscoplastic material: shear_rate, mu_eff, tau_y, lambda, yielded
  // state
  bool release_time = true;  // timed gates
  bool at_rest = true;       // the phase change's clocks
  bool pore = true;          // an evolving pore pressure: sigma_eff, solid_frac, coarse, sorting
  bool bed_reference = true;  // bed sediment: initial_position, displacement (erosion)
  bool lagged_rheology = true;  // numerics.rheology_update: lagged: lagged_mu_eff, lagged_lambda
  bool wall_surface = true;     // walls.impermeable and a wall shape that knows its faces
  bool smooth_wall = true;      // some wall particle is of a smooth surface (side_walls: smooth)
};

template <int D>
struct Particles {
  // ---- state --------------------------------------------------------------------
  std::vector<std::uint32_t> id;  // index at creation; stable across sorting
  std::vector<Vec<D>> x;          // position
  std::vector<Vec<D>> v;          // velocity v^n
  std::vector<Vec<D>> v_prev;     // velocity v^{n-1} (Verlet history)
  std::vector<Real> rho;          // density rho^n
  std::vector<Real> rho_prev;     // density rho^{n-1} (Verlet history)
  std::vector<Real> mass;
  // (x0, disp and the five after phase are empty in runs that do not use them: OptionalFields)
  std::vector<Vec<D>> x0;    // initial position (erosion: initial bed surface)
  std::vector<Vec<D>> disp;  // displacement since the start, unwrapped across periodic sides
  std::vector<std::uint8_t> material;
  std::vector<Phase> phase;
  std::vector<Real> at_rest;       // time a mobile bed particle has been at rest, unyielded; a static one overloaded (criterion: stress)
  std::vector<Real> release_time;  // a gate particle is removed at this time (else infinity)
  std::vector<Real> sigma_eff;     // effective pressure sigma' (evolving pore pressure)
  std::vector<Real> solid_frac;    // solid volume fraction m (evolving pore pressure)
  std::vector<Real> coarse;        // coarse-grain fraction chi (evolving pore pressure; 0 without segregation)
  std::vector<Real> sorting;       // how far its column has sorted vertically, g in [0, 1] (segregation with a sorting_length)
  // numerics.rheology_update: lagged: the mu_eff and lambda of the last evaluation, which the
  // next force pass takes (state: a restart goes on with them)
  std::vector<Real> mu_lag;
  std::vector<Real> lambda_lag;
  // a wall particle next to its shape's wetted face: the vector to the face, along its
  // outward normal; zero for every other particle (physics/wall_surface.hpp)
  std::vector<Vec<D>> wall_surface;
  // 1: a wall particle of a smooth surface, free slip under walls.slip: coulomb (Seed::smooth)
  std::vector<std::uint8_t> smooth_wall;

  // ---- derived every step -------------------------------------------------------
  std::vector<Real> p;                // pressure, Tait EOS (1.4)
  std::vector<Real> inv_rho;          // 1 / rho, for the pair terms
  std::vector<Vec<D>> acc;            // dv/dt (1.2)
  std::vector<Vec<D>> x_start;        // x^n during a symplectic step
  std::vector<Vec<D>> v_wall;         // velocity a wall particle shows in viscous terms (no-slip)
  std::vector<Real> drho;             // drho/dt (1.1) + density diffusion
  std::vector<Real> signal;           // max_j h |v_ij . r_ij| / (r^2 + eta^2), for the time step
  std::vector<Mat<D>> tau;            // viscous (deviatoric) stress, tau = 2 mu_eff D (3.1)
  // the rheology's (empty without a viscoplastic material: OptionalFields::rheology)
  std::vector<Real> shear_rate;       // equivalent shear rate sqrt(2 D:D)
  std::vector<Real> mu_eff;           // effective dynamic viscosity (3.2), after the cap
  std::vector<Real> tau_y;            // yield stress (MC, or DP (3.4)-(3.5) with softening (3.9))
  std::vector<Real> lambda;           // pore-pressure ratio p_pw / p_tot (3.8), clamped
  std::vector<std::uint8_t> yielded;  // rheology says the particle has yielded (phase change)
  std::vector<std::uint8_t> active;   // moves, or a moving particle is listed as its neighbour

  OptionalFields optional;

  std::size_t size() const { return x.size(); }

  // f(name, vector&) for every state field, in a fixed order (checkpoint layout).
  template <class F>
  void visit_state(F&& f) {
    visit_state_of(*this, f);
  }
  template <class F>
  void visit_state(F&& f) const {
    visit_state_of(*this, f);
  }

  template <class F>
  void visit_derived(F&& f) {
    f("pressure", p);
    f("inv_rho", inv_rho);
    f("acceleration", acc);
    f("x_start", x_start);
    f("v_wall", v_wall);
    f("drho", drho);
    f("signal", signal);
    f("tau", tau);
    f("shear_rate", shear_rate);
    f("mu_eff", mu_eff);
    f("tau_y", tau_y);
    f("lambda", lambda);
    f("yielded", yielded);
    f("active", active);
  }

  // Appends one particle to the state fields the run keeps (`optional`, all by default);
  // derived fields are sized by resize_derived().
  void push_back(const Vec<D>& pos, const Vec<D>& vel, Real density, Real m, std::uint8_t mat, Phase ph) {
    id.push_back(static_cast<std::uint32_t>(id.size()));
    x.push_back(pos);
    v.push_back(vel);
    v_prev.push_back(vel);
    rho.push_back(density);
    rho_prev.push_back(density);
    mass.push_back(m);
    if (optional.bed_reference) {
      x0.push_back(pos);
      disp.push_back(Vec<D>::Zero());
    }
    material.push_back(mat);
    phase.push_back(ph);
    if (optional.at_rest) at_rest.push_back(0);
    if (optional.release_time) release_time.push_back(std::numeric_limits<Real>::infinity());
    if (optional.pore) {
      sigma_eff.push_back(0);
      solid_frac.push_back(0);
      coarse.push_back(0);
      sorting.push_back(0);
    }
    if (optional.lagged_rheology) {
      mu_lag.push_back(0);
      lambda_lag.push_back(0);
    }
    if (optional.wall_surface) wall_surface.push_back(Vec<D>::Zero());
    if (optional.smooth_wall) smooth_wall.push_back(0);
  }

  // Room for n particles in the state fields the run keeps (the set-up's, made once).
  void reserve(std::size_t n) {
    visit_state([&](const char* name, auto& field) {
      if (keeps_state(name)) field.reserve(n);
    });
  }

  // Sizes the derived fields to the particle count (new entries are zero), the optional
  // ones the run does not need to nothing.
  void resize_derived() {
    const std::size_t n = size();
    visit_derived([&](const char* name, auto& field) {
      using T = typename std::decay_t<decltype(field)>::value_type;
      if (!keeps_derived(name))
        std::vector<T>().swap(field);
      else if constexpr (std::is_arithmetic_v<T>)
        field.resize(n, T{0});
      else
        field.resize(n, T::Zero());
    });
  }

  // False for a derived field the run does not keep (the one place that says which
  // field each OptionalFields flag covers, as keeps_state for the state).
  bool keeps_derived(std::string_view name) const {
    if (name == "tau") return optional.tau;
    if (name == "x_start") return optional.x_start;
    if (name == "v_wall") return optional.v_wall;
    if (name == "shear_rate" || name == "mu_eff" || name == "tau_y" || name == "lambda" || name == "yielded")
      return optional.rheology;
    return true;
  }

  // Frees the state fields the run does not use (after the set-up, and after a restart
  // that read them from an older checkpoint).
  void drop_unused_state() {
    visit_state([&](const char* name, auto& field) {
      if (!keeps_state(name)) std::decay_t<decltype(field)>().swap(field);
    });
  }

  // False for a state field the run does not keep (the one place that says which field
  // each OptionalFields flag covers).
  bool keeps_state(std::string_view name) const {
    if (name == "release_time") return optional.release_time;
    if (name == "at_rest") return optional.at_rest;
    if (name == "sigma_eff" || name == "solid_frac" || name == "coarse" || name == "sorting") return optional.pore;
    if (name == "initial_position" || name == "displacement") return optional.bed_reference;
    if (name == "lagged_mu_eff" || name == "lagged_lambda") return optional.lagged_rheology;
    if (name == "wall_surface") return optional.wall_surface;
    if (name == "smooth_wall") return optional.smooth_wall;
    return true;
  }

  // new[k] = old[order[k]] for every state field (those the run keeps) and the pressure (derived, but
  // computed once per step after the update); with `all_derived`, for every field.
  void permute(const std::vector<std::uint32_t>& order, bool all_derived = false);

  // Keeps the particles whose keep[i] != 0, in their current order. Returns how many
  // were removed.
  std::size_t compact(const std::vector<std::uint8_t>& keep);

 private:
  template <class Self, class F>
  static void visit_state_of(Self& self, F& f) {
    f("id", self.id);
    f("position", self.x);
    f("velocity", self.v);
    f("velocity_prev", self.v_prev);
    f("density", self.rho);
    f("density_prev", self.rho_prev);
    f("mass", self.mass);
    f("initial_position", self.x0);
    f("displacement", self.disp);
    f("material", self.material);
    f("phase", self.phase);
    f("at_rest", self.at_rest);
    f("release_time", self.release_time);
    f("sigma_eff", self.sigma_eff);
    f("solid_frac", self.solid_frac);
    f("coarse", self.coarse);
    f("sorting", self.sorting);
    f("lagged_mu_eff", self.mu_lag);
    f("lagged_lambda", self.lambda_lag);
    f("wall_surface", self.wall_surface);
    f("smooth_wall", self.smooth_wall);
  }

  template <class T>
  void permute_field(std::vector<T>& field, const std::vector<std::uint32_t>& order);
};

}  // namespace df
