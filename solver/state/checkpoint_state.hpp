// A simulation's state as raw arrays (core/solver_state.hpp), built on
// Particles::visit_state, and back: what checkpoints hold.
#pragma once

#include "core/neighbour_list.hpp"
#include "core/particles.hpp"
#include "core/solver_state.hpp"
#include "diagnostics/bed_grid.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace df {

// The counters of a run, beside the particles.
struct StepCounters {
  Real time = 0;
  std::uint64_t steps = 0;
  int verlet_counter = 0;
  std::size_t removed = 0;   // particles that left the domain
  std::size_t released = 0;  // gate particles removed
  std::uint64_t held = 0;    // moving particles put back on a wall's face (walls.impermeable), summed over steps
};

// `bed_surface`: the rate criterion's eroded surface per bed cell (empty without it).
template <int D>
SolverState save_state(const Particles<D>& P, const StepCounters& c, const NeighbourList<D>& nlist,
                       const BedGrid<D>& bed, const std::vector<Real>& bed_surface);

// Replaces the particles, counters, the bed grid's initial state and `bed_surface` (empty
// where the checkpoint has none: the surfaces start again from the bed's top); derived
// fields are resized, not computed. Returns the positions the neighbour lists were built
// from. Throws std::runtime_error if the arrays do not fit.
template <int D>
std::vector<Vec<D>> restore_state(const SolverState& s, Particles<D>& P, StepCounters& c, BedGrid<D>& bed,
                                  std::vector<Real>& bed_surface);

}  // namespace df
