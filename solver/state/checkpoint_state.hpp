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
};

template <int D>
SolverState save_state(const Particles<D>& P, const StepCounters& c, const NeighbourList<D>& nlist,
                       const BedGrid<D>& bed);

// Replaces the particles, counters and the bed grid's initial state (derived fields are
// resized, not computed); returns the positions the neighbour lists were built from.
// Throws std::runtime_error if the arrays do not fit.
template <int D>
std::vector<Vec<D>> restore_state(const SolverState& s, Particles<D>& P, StepCounters& c, BedGrid<D>& bed);

}  // namespace df
