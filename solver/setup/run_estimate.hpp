// What a case will ask of the machine, estimated from its geometry and dp before any
// particle is made (so that a mistaken dp is refused at once, not after the machine has
// run out of memory): particles by kind, the neighbour-list entries, and the memory the
// run needs. The memory model is the byte size of every per-particle array the solver
// keeps (taken from the field types themselves), the Verlet lists, the set-up's
// transient seeds and the output buffers; docs/running.md compares it with measured peaks.
#pragma once

#include "config/case_config.hpp"

#include <string>

namespace df {

struct RunEstimate {
  double boundary = 0, fluid = 0, sediment = 0;  // particles by kind
  double neighbours = 0;                         // lattice neighbours within support + skin of one particle
  double list_entries = 0;                       // Verlet-list entries (wall-wall pairs are not listed)

  // bytes the run adds to the process, by what holds them
  double fields = 0;  // particle arrays (state, derived, sort scratch, per-particle scratch)
  double lists = 0;   // Verlet lists, their build scratch and the cell-grid keys
  double setup = 0;   // set-up's transient: the seeds and the overlap check (freed before the run)
  double output = 0;  // buffers an output sink builds from the fields (VTK points and cells)
  double insitu = 0;  // ParaView's Python and rendering for in-situ pipelines: set by the
                      // command, which knows the pipelines (app/insitu_setup.hpp)

  double particles() const { return boundary + fluid + sediment; }
  // Peak of the run: the larger of set-up and stepping, plus output and in situ.
  double peak_bytes() const;
};

// Throws CaseError as the geometry does for a region smaller than dp.
// `vtk_output`: particle files are written (output.vtk, an application setting).
RunEstimate estimate_run(const CaseConfig& cfg, bool vtk_output = true);

// "456 MiB", "1.23 GiB", "2.2 TiB", "7.8e+18 B" for the messages.
std::string format_bytes(double bytes);

}  // namespace df
