// What output sinks see of a simulation (core/state_view.hpp): its particle fields,
// the flow diagnostics and the bed grid evaluated now. Reads the simulation and changes
// nothing; the view owns what it computed.
#pragma once

#include "config/case_config.hpp"
#include "core/neighbour_list.hpp"
#include "core/particles.hpp"
#include "core/state_view.hpp"
#include "diagnostics/bed_grid.hpp"
#include "physics/material.hpp"
#include "state/checkpoint_state.hpp"

#include <vector>

namespace df {

template <int D>
struct OutputSources {
  const Particles<D>& particles;
  const NeighbourList<D>& neighbours;
  const std::vector<Material>& materials;
  const BedGrid<D>& bed;
  const DiagnosticsConfig& diagnostics;
  Vec<D> gravity;
  Real dp = 0;
  Real dt = 0;  // the last step's
  StepCounters counters;
  // the rate criterion's eroded surface per bed cell (physics/erosion_by_stress.hpp; empty
  // before its first step); nullptr without the criterion
  const std::vector<Real>* bed_surface = nullptr;
};

template <int D>
StateView output_view(const OutputSources<D>& in);

}  // namespace df
