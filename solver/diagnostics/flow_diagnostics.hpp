// Scalars that describe the flow, evaluated at output time (plain C++; written to CSV
// by adaptors/csv and published to Catalyst by adaptors/catalyst).
#pragma once

#include "config/case_config.hpp"
#include "core/neighbour_list.hpp"
#include "core/particles.hpp"
#include "core/state_view.hpp"
#include "physics/material.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace df {

// Flowing material: fluid and mobile sediment. The front is the farthest position
// along +x of a flowing particle with at least `min_neighbours` flowing neighbours in
// its support, so isolated splashes do not count. Entrained volume: bed sediment that
// has been displaced more than one particle spacing (m^3, or m^2 per metre in 2-D).
// Gauges (diagnostics.gauges): at each section x_g, the flow thickness h_<x_g> (volume of
// flowing material in the window |x - x_g| < w/2, across the centre band in 3-D, per unit
// area), the basal normal stress sigma_<x_g> (the bed-normal weight of that flowing
// material per unit area, gravity's last component being the bed normal in the flume's
// bed-aligned frame) and the basal pore pressure pbed_<x_g> (sigma less the effective
// stress at the bed: the particles' effective pressure, sigma'_j where the pore pressure
// evolves, else (1 - lambda_j) w_j, fitted against the weight above them w_j by a line
// and taken at w = sigma).
// Reaches (diagnostics.reaches): at each section x_r, volume_behind_<x_r>, the volume of
// flowing material upstream of it (x < x_r; m^2 per metre in 2-D), which says where the
// mass of a flow is.
// `removed`: particles that have left the domain so far; `held`: moving particles put back
// on a wall's face so far, summed over the steps (walls.impermeable: physics/wall_surface.hpp).
template <int D>
DiagnosticsView flow_diagnostics(const DiagnosticsConfig& cfg, const Particles<D>& P, const NeighbourList<D>& nlist,
                                 const std::vector<Material>& materials, const Vec<D>& gravity, Real dp,
                                 std::size_t removed, std::uint64_t held);

// Name of a gauge's column: h_32, sigma_2.5
std::string gauge_name(const char* prefix, Real x);

}  // namespace df
