// One SPH-HBP-DP simulation in D dimensions. step() is the paper's time step, stage by
// stage; everything it needs lives in this object (no global state).
#pragma once

#include "config/case_config.hpp"
#include "core/cell_grid.hpp"
#include "core/domain.hpp"
#include "core/kernel.hpp"
#include "core/neighbour_list.hpp"
#include "core/particles.hpp"
#include "diagnostics/bed_grid.hpp"
#include "physics/basal_friction.hpp"
#include "physics/erosion_by_stress.hpp"
#include "physics/material.hpp"
#include "physics/pore_pressure_pass.hpp"
#include "physics/segregation_pass.hpp"
#include "physics/wall_surface.hpp"
#include "run/solver.hpp"
#include "setup/initial_state.hpp"
#include "state/checkpoint_state.hpp"

#include <cstdint>
#include <vector>

namespace df {

template <int D>
class Simulation final : public Solver {
 public:
  explicit Simulation(const CaseConfig& cfg);
  Simulation(const CaseConfig& cfg, InitialState<D> initial);

  void step() override;

  Real time() const override { return counters_.time; }
  std::uint64_t step_count() const override { return counters_.steps; }
  std::size_t particle_count() const override { return P_.size(); }
  std::size_t removed_count() const override { return counters_.removed; }
  std::size_t released_count() const { return counters_.released; }
  const StepInfo& last_step() const override { return info_; }
  const CaseConfig& config() const override { return cfg_; }
  int dimension() const override { return D; }
  Real smoothing_length() const override { return kernel_.h(); }
  std::vector<std::string> setup_notes() const override { return notes_; }
  StateView view() const override;          // state/output_view.hpp
  SolverState save_state() const override;  // state/checkpoint_state.hpp
  void restore_state(const SolverState& state) override;
  std::string guard_violation() const override;  // state/guard.hpp

  const Particles<D>& particles() const { return P_; }
  const std::vector<Material>& materials() const { return materials_; }
  const Domain<D>& domain() const { return grid_.domain(); }
  const NeighbourList<D>& neighbours() const { return nlist_; }
  const BedGrid<D>& bed_grid() const { return bed_; }
  const WendlandC2<D>& kernel() const { return kernel_; }
  Real dp() const { return cfg_.dp; }

 private:
  // Sorts the particles by cell (every field, derived ones too, moves with its
  // particle) and builds the neighbour lists. Called at set-up, and after a step that
  // removed particles or moved one half the skin since the last build, so the lists
  // are valid whenever step() returns.
  void rebuild_neighbours();
  void find_wall_faces();  // after a build (walls.impermeable)

  // the stages of step(), in order
  void advance_verlet();
  void advance_symplectic();
  void advance_leapfrog();
  void evaluate_rates();    // compute_rheology() then compute_forces()
  void compute_rheology();  // velocity gradient, (3.3), (3.2), yield, (3.8)-(3.9)
  void compute_forces();    // (1.1) with density diffusion, (1.2); with the lagged rheology, grad u too
  Real time_step();         // (2.5)
  void verlet_update(Real dt);  // with the Euler step's counter
  void change_phase();     // section 3.1
  bool remove_escaped();   // true if any particle was removed
  bool release_gates();    // removes gate particles whose time has come; true if any
  void update_pressure();  // Tait (1.4)

  CaseConfig cfg_;
  Particles<D> P_;
  std::vector<Material> materials_;
  WendlandC2<D> kernel_;
  CellGrid<D> grid_;  // cells of support + skin, for building the lists
  NeighbourList<D> nlist_;
  std::size_t split_at_build_ = 0;  // the build whose lists nlist_ last split among the threads
  // the build whose lists P_.active was found from, and whether a phase changed since
  std::size_t active_at_build_ = static_cast<std::size_t>(-1);
  bool phases_changed_ = true;
  BedGrid<D> bed_;
  Vec<D> gravity_;
  Real eta2_;
  BasalFriction friction_;  // walls.slip: coulomb
  Real c_max_ = 0;          // largest sound speed
  Real expected_max_speed_ = 0;
  bool viscoplastic_ = false;   // some material is viscoplastic: viscous stress from mu_eff
  bool viscous_walls_ = false;  // physical viscosity and no-slip walls: walls need their no-slip velocity
  bool pore_pressure_ = false;  // some material's pore pressure evolves
  bool segregation_ = false;    // and segregates (pore_pressure.segregation: beta > 0 or profile)
  // numerics.rheology_update: lagged: the force pass gathers the velocity gradient and takes
  // the last evaluation's mu_eff; `lag_ready_` once there is a last evaluation (or a restart)
  bool lagged_rheology_ = false;
  bool impermeable_ = false;  // walls.impermeable: particles that cross a wall's face go back on it
  WallFaces<D> wall_faces_;   // ... the face particles near each moving particle
  bool lag_ready_ = false;
  std::vector<std::uint16_t> debris_neighbours_;  // scratch: from the force pass to the laws
  std::vector<Real> depth_;     // scratch: the flow depth of each column (pore pressure)
  std::vector<Vec<D>> column_velocity_;  // scratch: each column's depth-averaged velocity (Voellmy)
  std::vector<Real> column_volume_;      // scratch: its moving volume
  SegregationScratch<D> segregation_scratch_;  // scratch: the columns' sums (segregation)
  ErosionByStress<D> erosion_;  // phase_change.criterion: stress or rate (its eroded surfaces)
  std::vector<Vec<D>> bed_force_;         // scratch: the force each particle puts on the static bed
  std::vector<std::uint8_t> failed_;      // scratch: static particles their column's stress fails
  bool stress_erosion() const {  // criterion: stress or rate
    return cfg_.phase_change.enabled && cfg_.phase_change.criterion != ErosionCriterion::Viscosity && bed_.cells() > 0;
  }
  bool rate_erosion() const { return stress_erosion() && cfg_.phase_change.criterion == ErosionCriterion::Rate; }
  std::vector<std::string> notes_;

  StepCounters counters_;
  bool gates_ = false;  // some particle waits for its release
  StepInfo info_;

  std::vector<std::uint32_t> order_;
  std::vector<std::uint8_t> keep_;           // scratch of the removals: 1 stays
  std::vector<std::uint8_t> phase_changed_;  // scratch of the phase change
};

}  // namespace df
