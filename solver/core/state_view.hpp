// What output sinks see of the solver: named, typed, contiguous arrays and a few
// scalars. No I/O here; sinks (VTK, Catalyst, CSV) live in adaptors/.
#pragma once

#include "core/solver_state.hpp"
#include "core/types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace df {

enum class FieldType { Float64, UInt8, UInt32 };

struct FieldView {
  std::string name;
  FieldType type = FieldType::Float64;
  int components = 1;          // 1, or the dimension for vectors
  const void* data = nullptr;  // count * components values, component-fastest
};

// Scalars computed by the solver's diagnostics at output time (solver/diagnostics).
struct DiagnosticsView {
  std::vector<std::string> names;
  std::vector<Real> values;
};

// A regular grid over the bed plane (solver/diagnostics/bed_grid.hpp): dims[0] x dims[1]
// cells (dims[1] = 1 in 2-D) of size `cell` from `origin`, values x-fastest.
struct BedView {
  std::array<int, 2> dims{0, 0};
  std::array<Real, 2> origin{0, 0};
  Real cell = 0;
  std::vector<FieldView> fields;  // Float64, one value per cell
};

struct StateView {
  int dimension = 2;
  Real dp = 0;  // particle spacing
  std::size_t count = 0;
  Real time = 0;
  std::uint64_t step = 0;
  Real dt = 0;
  std::vector<FieldView> fields;  // "position" first
  DiagnosticsView diagnostics;
  BedView bed;
  // The full state for checkpoints, built when a sink asks for it.
  std::function<SolverState()> snapshot;
  // What the view computed and owns (the bed fields); the particle fields point into the
  // solver.
  std::shared_ptr<const void> owned;

  const FieldView* find(const std::string& name) const {
    for (const auto& f : fields)
      if (f.name == name) return &f;
    return nullptr;
  }
};

}  // namespace df
