#include "simulation.hpp"

#include "core/format.hpp"
#include "core/neighbour_list_impl.hpp"
#include "core/parallel.hpp"
#include "physics/flow_columns.hpp"
#include "physics/force_pass.hpp"
#include "physics/integrators.hpp"
#include "physics/operators.hpp"
#include "physics/rheology_pass.hpp"
#include "physics/segregation_pass.hpp"
#include "physics/wall_surface.hpp"
#include "state/guard.hpp"
#include "state/output_view.hpp"
#include "yaml/case_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace df {

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();

}  // namespace

template <int D>
Simulation<D>::Simulation(const CaseConfig& cfg) : Simulation(cfg, build_initial_state<D>(cfg)) {}

template <int D>
Simulation<D>::Simulation(const CaseConfig& cfg, InitialState<D> initial)
    : cfg_(cfg),
      P_(std::move(initial.particles)),
      materials_(std::move(initial.materials)),
      kernel_(df::smoothing_length(D, cfg.numerics.coefh, cfg.dp)),
      grid_(make_cell_grid<D>(initial.domain, kernel_.support() * (1.0 + cfg.numerics.neighbour_skin), cfg,
                              cfg.numerics.cell_subdivision)),
      nlist_(initial.domain, kernel_.support(), kernel_.support() * cfg.numerics.neighbour_skin,
             cfg.numerics.neighbour_search),
      bed_(P_, cfg.dp, cfg.diagnostics.bed_cell > 0 ? cfg.diagnostics.bed_cell : 4 * cfg.dp),
      gravity_(to_vec<D>(cfg.gravity)),
      eta2_(0.01 * kernel_.h() * kernel_.h()),
      friction_(cfg.walls, kernel_, cfg.dp, to_vec<D>(cfg.gravity).norm()),
      notes_(std::move(initial.notes)) {
  expected_max_speed_ = initial.expected_max_speed;
  for (const auto& m : materials_) {
    c_max_ = std::max(c_max_, m.eos.c0());
    viscoplastic_ = viscoplastic_ || m.viscoplastic();
    pore_pressure_ = pore_pressure_ || m.pore.has_value();
    segregation_ = segregation_ || m.segregates();
  }
  viscous_walls_ = P_.optional.v_wall;  // set with the particles (setup/initial_state.hpp)
  lagged_rheology_ = P_.optional.lagged_rheology;
  impermeable_ = P_.optional.wall_surface;  // walls.impermeable and some wall knows its face
  for (Real t : P_.release_time) gates_ = gates_ || t < std::numeric_limits<Real>::infinity();
  std::size_t counts[4] = {0, 0, 0, 0};
  for (Phase ph : P_.phase) ++counts[static_cast<int>(ph)];
  notes_.push_back("dp = " + format_number(cfg.dp) + " m, h = " + format_number(kernel_.h()) + " m (coefh " +
                   format_number(cfg.numerics.coefh) + "), " + std::to_string(P_.size()) +
                   " particles: " + std::to_string(counts[0]) + " boundary, " + std::to_string(counts[1]) + " fluid, " +
                   std::to_string(counts[2] + counts[3]) + " sediment");
  std::ostringstream cells;
  cells << "cells:";
  for (int a = 0; a < D; ++a) cells << (a ? " x " : " ") << grid_.cells()[static_cast<std::size_t>(a)];
  notes_.push_back(cells.str());
  if (!cfg.phase_change.enabled)
    for (auto& ph : P_.phase)
      if (ph == Phase::SedimentStatic) ph = Phase::SedimentMobile;
  update_pressure();
  initial_pore_pressure(P_, materials_);  // a restart overwrites it with its own
  rebuild_neighbours();
  info_.dt_viscous = kInf;
}

// ---------------------------------------------------------------------------------
// The time step. Each stage is one function below; equation numbers are the paper's.
template <int D>
void Simulation<D>::step() {
  if (gates_ && release_gates()) rebuild_neighbours();  // a timed gate opens
  switch (cfg_.numerics.integrator) {
    case Integrator::Symplectic: advance_symplectic(); break;
    case Integrator::Leapfrog: advance_leapfrog(); break;
    case Integrator::Verlet: advance_verlet(); break;
  }
  if (impermeable_) {  // what crossed a wall's face goes back on it (physics/wall_surface.hpp)
    info_.held = wall_faces_.hold(P_, grid_.domain(), cfg_.dp);
    counters_.held += info_.held;
  }
  // static <-> mobile sediment (3.1); the faces' candidates of the static bed were found at the build
  if (cfg_.phase_change.enabled) change_phase();
  const bool removed = remove_escaped();          // particles that left the domain
  update_pressure();                              // Tait (1.4) for the new densities
  if (pore_pressure_) pore_pressure_pass(P_, materials_, grid_.domain(), cfg_.dp, info_.dt, depth_);  // sigma', m
  if (removed || nlist_.stale(P_.x, [&](std::size_t i) { return !moves(P_.phase[i]); }))
    rebuild_neighbours();  // Verlet lists, cell sort
  if (segregation_) segregation_pass(P_, materials_, grid_.domain(), info_.dt, segregation_scratch_);  // chi
  counters_.time += info_.dt;
  ++counters_.steps;
}

// Rates of change at the current state: rheology and yield, then the forces.
template <int D>
void Simulation<D>::evaluate_rates() {
  // walls (boundary, static bed) far from anything moving have nothing to compute; what
  // is listed and what moves change only at a build and a phase change
  const bool find_active = active_at_build_ != nlist_.builds() || phases_changed_;
  for_each_particle(P_.size(), [&](std::size_t i) {
    P_.inv_rho[i] = 1.0 / P_.rho[i];
    if (find_active)
      P_.active[i] = moves(P_.phase[i]) || nlist_.any_listed(i, [&](std::size_t j) { return moves(P_.phase[j]); });
  });
  active_at_build_ = nlist_.builds();
  phases_changed_ = false;
  if (split_at_build_ != nlist_.builds()) {  // the pair passes' thread ranges, by what is active
    nlist_.split([&](std::size_t i) { return P_.active[i] != 0; });
    split_at_build_ = nlist_.builds();
  }
  if (cfg_.numerics.boundary == BoundaryModel::Extrapolated) {
    // boundary particles take the pressure of the fluid around them, and the density
    // that goes with it; so does a static bed with a Coulomb surface (walls.slip:
    // coulomb) where something moves near it: the friction's normal stress is the load
    const bool bed_walls = friction_.on;
    for_each_particle_balanced(nlist_.ranges(), P_.size(), [&](std::size_t i) {
      const bool wall = P_.phase[i] == Phase::Boundary ||
                        (bed_walls && P_.phase[i] == Phase::SedimentStatic && P_.active[i]);
      if (!wall) return;
      const Tait& eos = materials_[P_.material[i]].eos;
      // an idle wall (nothing moving listed) is at rest, p = 0 and rho_0, from the last
      // evaluation on: left as it is, not written again
      if (!P_.active[i] && P_.p[i] == 0 && P_.rho[i] == eos.rho0()) return;
      // a static bed particle with nothing moving within its support keeps its own
      const Real fallback = P_.phase[i] == Phase::Boundary ? 0.0 : P_.p[i];
      P_.p[i] = P_.active[i] ? wall_pressure(i, P_, nlist_, kernel_, gravity_, fallback) : 0.0;
      P_.rho[i] = eos.density(P_.p[i]);
      P_.inv_rho[i] = 1.0 / P_.rho[i];
    });
  }
  if (viscous_walls_)  // no-slip velocity the walls show in the viscous terms
    for_each_particle_balanced(nlist_.ranges(), P_.size(), [&](std::size_t i) {
      P_.v_wall[i] = moves(P_.phase[i]) || !P_.active[i] ? Vec<D>::Zero() : wall_velocity(i, P_, nlist_, kernel_);
    });
  if (!lagged_rheology_) {
    if (viscoplastic_) compute_rheology();  // grad u, D (3.3), mu_eff (3.2), tau_y (3.4)-(3.9)
    compute_forces();                       // drho/dt (1.1) + diffusion, du/dt (1.2)
    return;
  }
  // the lagged rheology: the force pass takes the mu_eff of the last evaluation (the first
  // evaluation of a run its own, from a rheology pass) and gathers grad u on its pairs, from
  // which the laws give this evaluation's mu_eff, tau_y, lambda and yield after it
  if (!lag_ready_) {
    compute_rheology();
    P_.mu_lag = P_.mu_eff;
    P_.lambda_lag = P_.lambda;
    lag_ready_ = true;
  }
  compute_forces();
  rheology_laws_pass(P_, materials_, cfg_.phase_change.yield_stress_ratio, debris_neighbours_);
}

// Verlet (the paper's scheme): one evaluation of the rates per step.
template <int D>
void Simulation<D>::advance_verlet() {
  evaluate_rates();
  verlet_update(time_step());  // (2.5); Euler every verlet_steps steps
}

// Symplectic predictor-corrector (DualSPHysics): two evaluations per step, explicit
// midpoint for the viscous terms, stable up to the viscous time-step limit.
template <int D>
void Simulation<D>::advance_symplectic() {
  evaluate_rates();
  const Real dt = time_step();                  // (2.5), from the rates at t^n
  df::symplectic_predict(P_, materials_, dt);  // to t^{n+1/2}
  update_pressure();
  evaluate_rates();
  df::symplectic_correct(P_, materials_, grid_.domain(), dt);  // to t^{n+1}
}

// Leapfrog: one evaluation of the rates a step, at x^n, rho^n and v^{n-1/2} (P_.v holds
// the half-step velocity), the kick, then drho/dt again with the kicked velocities for
// the drift of densities and positions (physics/integrators.hpp).
template <int D>
void Simulation<D>::advance_leapfrog() {
  evaluate_rates();
  const Real dt = time_step();  // (2.5), from the rates at t^n
  df::leapfrog_kick(P_, dt);    // v^{n+1/2}
  density_rate_pass(P_, nlist_, kernel_, materials_, cfg_.numerics, eta2_, gravity_, grid_.domain());
  df::leapfrog_drift(P_, materials_, grid_.domain(), dt);  // rho^{n+1}, x^{n+1}
}

template <int D>
void Simulation<D>::rebuild_neighbours() {
  grid_.sort_order(P_.x, order_);
  bool identity = true;
  for (std::size_t k = 0; k < order_.size() && identity; ++k) identity = order_[k] == k;
  if (!identity) P_.permute(order_, true);
  nlist_.build(grid_, P_.x, [&](std::size_t i) { return P_.phase[i] == Phase::Boundary; });
  if (impermeable_) find_wall_faces();
}

// The face particles near each moving particle (physics/wall_surface.hpp): within dp and
// the lists' skin.
template <int D>
void Simulation<D>::find_wall_faces() {
  wall_faces_.find(P_, nlist_, grid_.domain(), cfg_.dp + kernel_.support() * cfg_.numerics.neighbour_skin);
}

template <int D>
void Simulation<D>::update_pressure() {
  for_each_particle(P_.size(), [&](std::size_t i) { P_.p[i] = materials_[P_.material[i]].eos.pressure(P_.rho[i]); });
}

// Velocity gradient and rheology of every non-boundary particle (physics/rheology_pass.hpp).
template <int D>
void Simulation<D>::compute_rheology() {
  rheology_pass(P_, nlist_, kernel_, materials_, cfg_.phase_change.yield_stress_ratio, friction_.on);
}

// Continuity with density diffusion, and the momentum equation (physics/force_pass.hpp).
template <int D>
void Simulation<D>::compute_forces() {
  ForceSettings<D> set{&cfg_.numerics, viscoplastic_, eta2_, friction_};
  set.density_rate = cfg_.numerics.integrator != Integrator::Leapfrog;  // its drho comes after the kick
  if (lagged_rheology_) {
    debris_neighbours_.resize(P_.size());  // written for every active particle, the only ones read
    set.debris_neighbours = &debris_neighbours_;
  }
  if (stress_erosion()) {
    bed_force_.resize(P_.size());
    set.bed_force = &bed_force_;
  }
  std::optional<FlowColumns<D>> cols;
  if (friction_.g_over_xi > 0 && cfg_.walls.turbulence_column > 0) {  // Voellmy on the depth-averaged speed
    cols.emplace(grid_.domain(), cfg_.walls.turbulence_column);
    column_mean_velocity(P_, *cols, column_velocity_, column_volume_);
    set.columns = &*cols;
    set.column_velocity = &column_velocity_;
  }
  force_pass(P_, nlist_, kernel_, materials_, set, gravity_, grid_.domain());
}

// Variable time step (2.5): dt = Co min(min_i sqrt(h/|f_i|), h/(c_s0 + max signal), h^2/nu_max)
template <int D>
Real Simulation<D>::time_step() {
  const Real h = kernel_.h();
  const std::size_t n = P_.size();
  const Real a_max =
      reduce_max<Real>(n, 0.0, [&](std::size_t i) { return moves(P_.phase[i]) ? P_.acc[i].norm() : 0.0; });
  const Real s_max = reduce_max<Real>(n, 0.0, [&](std::size_t i) { return P_.signal[i]; });
  Real nu_max = 0;
  std::size_t capped = 0;
  if (viscoplastic_) {
    nu_max =
        reduce_max<Real>(n, 0.0, [&](std::size_t i) { return moves(P_.phase[i]) ? P_.mu_eff[i] / P_.rho[i] : 0.0; });
    capped = reduce_sum<std::size_t>(n, 0, [&](std::size_t i) {
      const Real cap = materials_[P_.material[i]].mu_max;
      return moves(P_.phase[i]) && cap > 0 && P_.mu_eff[i] >= cap ? std::size_t{1} : std::size_t{0};
    });
  } else if (cfg_.numerics.viscosity == ViscosityModel::Laminar) {
    for (const auto& m : materials_) nu_max = std::max(nu_max, m.nu);
  }
  info_.dt_force = a_max > 0 ? std::sqrt(h / a_max) : kInf;
  info_.dt_acoustic = h / (c_max_ + s_max);
  info_.dt_viscous = nu_max > 0 ? h * h / nu_max : kInf;
  info_.nu_max = nu_max;
  info_.capped = capped;
  Real dt = cfg_.numerics.cfl * std::min({info_.dt_force, info_.dt_acoustic, info_.dt_viscous});
  if (cfg_.numerics.dt_max > 0) dt = std::min(dt, cfg_.numerics.dt_max);
  if (cfg_.numerics.dt_fixed > 0) dt = cfg_.numerics.dt_fixed;  // the user takes over
  info_.dt = dt;
  return dt;
}

template <int D>
void Simulation<D>::verlet_update(Real dt) {
  const bool euler = counters_.verlet_counter == 0;
  counters_.verlet_counter = (counters_.verlet_counter + 1) % cfg_.numerics.verlet_steps;
  df::verlet_update(P_, materials_, grid_.domain(), dt, euler);
}

template <int D>
StateView Simulation<D>::view() const {
  StateView s = output_view<D>({P_, nlist_, materials_, bed_, cfg_.diagnostics, gravity_, cfg_.dp, info_.dt, counters_,
                                rate_erosion() ? &erosion_.surface() : nullptr});
  s.snapshot = [this] { return save_state(); };
  return s;
}

template <int D>
SolverState Simulation<D>::save_state() const {
  return df::save_state(P_, counters_, nlist_, bed_, erosion_.surface());
}

template <int D>
void Simulation<D>::restore_state(const SolverState& s) {
  // a checkpoint older than walls.impermeable holds no wall faces: they are the set-up's,
  // found by id (the case is the one the checkpoint was written for)
  std::vector<Vec<D>> faces_by_id;
  if (impermeable_ && std::none_of(s.arrays.begin(), s.arrays.end(),
                                   [](const RawArray& a) { return a.name == "wall_surface"; })) {
    faces_by_id.assign(P_.size(), Vec<D>::Zero());
    for (std::size_t k = 0; k < P_.size(); ++k) faces_by_id[P_.id[k]] = P_.wall_surface[k];
  }
  std::vector<Real> surface;
  const std::vector<Vec<D>> built = df::restore_state(s, P_, counters_, bed_, surface);
  if (!faces_by_id.empty())
    for (std::size_t k = 0; k < P_.size(); ++k)
      if (P_.id[k] < faces_by_id.size()) P_.wall_surface[k] = faces_by_id[P_.id[k]];
  erosion_.set_surface(std::move(surface));
  gates_ = false;
  for (Real t : P_.release_time) gates_ = gates_ || t < kInf;
  // the lists as they were: built from the positions of the last build, in the order
  // the particles were sorted then (so the sort below is the identity)
  grid_.sort_order(built, order_);
  for (std::size_t k = 0; k < order_.size(); ++k)
    if (order_[k] != k) throw std::runtime_error("the checkpoint's particles are not in cell order");
  nlist_.build(grid_, built, [&](std::size_t i) { return P_.phase[i] == Phase::Boundary; });
  if (impermeable_) find_wall_faces();
  update_pressure();
  lag_ready_ = lagged_rheology_;  // the checkpoint's lagged mu_eff and lambda (restore_state refuses one without)
}

template <int D>
std::string Simulation<D>::guard_violation() const {
  return df::guard_violation(cfg_.guard, P_, materials_, expected_max_speed_, counters_);
}

template class Simulation<2>;
template class Simulation<3>;

std::unique_ptr<Solver> make_solver(const CaseConfig& cfg) {
  if (cfg.dimension == 2) return std::make_unique<Simulation<2>>(cfg);
  return std::make_unique<Simulation<3>>(cfg);
}

}  // namespace df
