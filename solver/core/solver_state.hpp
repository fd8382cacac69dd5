// The complete state of a run as raw arrays and scalars: what a checkpoint holds
// (built by state/checkpoint_state.hpp on Particles::visit_state).
#pragma once

#include "core/types.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace df {

struct RawArray {
  std::string name;
  std::size_t element_size = 0;
  std::size_t count = 0;
  std::vector<char> bytes;
};

struct SolverState {
  int dimension = 0;
  Real time = 0;
  std::uint64_t steps = 0;
  std::int64_t verlet_counter = 0;
  std::uint64_t removed = 0;
  std::uint64_t released = 0;
  std::vector<RawArray> arrays;  // every particle state field, the neighbour-list build
                                 // positions and the bed grid's initial state
};

}  // namespace df
