// The dimension-agnostic face of a simulation, used by the run driver and the
// command line. make_solver() picks Simulation<2> or Simulation<3> from the case.
#pragma once

#include "config/case_config.hpp"
#include "core/solver_state.hpp"
#include "core/state_view.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace df {

// What one step did, for the log and the progress line.
struct StepInfo {
  Real dt = 0;
  Real dt_force = 0;          // min_i sqrt(h / |f_i|)
  Real dt_acoustic = 0;       // h / (c_s0 + max viscous signal)
  Real dt_viscous = 0;        // h^2 / nu_max (infinite when no viscosity limits)
  Real nu_max = 0;            // largest effective kinematic viscosity among mobile particles
  std::size_t capped = 0;     // mobile particles whose mu_eff hit mu_max
  std::size_t removed = 0;    // particles that left the domain in this step
  std::size_t held = 0;       // moving particles put back on a wall's face in this step (walls.impermeable)
  std::size_t mobilised = 0;  // static -> mobile sediment in this step
  std::size_t deposited = 0;  // mobile -> static sediment in this step
};

class Solver {
 public:
  virtual ~Solver() = default;

  virtual void step() = 0;
  virtual Real time() const = 0;
  virtual std::uint64_t step_count() const = 0;
  virtual std::size_t particle_count() const = 0;
  virtual std::size_t removed_count() const = 0;
  virtual const StepInfo& last_step() const = 0;
  virtual const CaseConfig& config() const = 0;
  virtual int dimension() const = 0;
  virtual Real smoothing_length() const = 0;
  // Lines describing what set-up chose (sound speeds, h, counts), for the log.
  virtual std::vector<std::string> setup_notes() const = 0;

  // The current state for output sinks, with the diagnostics evaluated now; changes
  // nothing. Valid until the next step().
  virtual StateView view() const = 0;

  // Everything needed to continue the run bitwise as if it had not stopped.
  virtual SolverState save_state() const = 0;
  // Replaces the state (of a solver built from the same case). Throws std::runtime_error
  // if the arrays do not fit.
  virtual void restore_state(const SolverState& state) = 0;

  // A one-line diagnosis if the state is blowing up (guard: non-finite values, densities
  // outside the band, speeds far above the expected maximum); empty otherwise.
  virtual std::string guard_violation() const = 0;
};

// Builds the initial state of a validated case. Throws CaseError.
std::unique_ptr<Solver> make_solver(const CaseConfig& cfg);

}  // namespace df
