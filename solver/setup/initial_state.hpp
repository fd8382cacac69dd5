// Turns a validated case into particles, materials and a domain: the only place where
// derived set-up quantities (sound speeds, masses, initial densities) are chosen.
#pragma once

#include "config/case_config.hpp"
#include "core/cell_grid.hpp"
#include "core/domain.hpp"
#include "core/particles.hpp"
#include "physics/material.hpp"

#include <string>
#include <vector>

namespace df {

template <int D>
struct InitialState {
  Particles<D> particles;
  std::vector<Material> materials;
  Domain<D> domain;
  Real expected_max_speed = 0;
  std::vector<std::string> notes;  // what was chosen, for the run log
};

// Throws CaseError for regions that hold no particle, particles outside the domain,
// and overlapping regions.
template <int D>
InitialState<D> build_initial_state(const CaseConfig& cfg);

// The optional derived fields the case's run reads: the stress tensor with the
// stress-tensor operator of a viscoplastic case, x^n with the symplectic scheme, the walls'
// no-slip velocity with physical viscosity on walls that are not free-slip (walls.slip:
// coulomb).
OptionalFields optional_fields(const CaseConfig& cfg);

// A cell grid over the domain; a periodic axis too short for it is a CaseError.
template <int D>
CellGrid<D> make_cell_grid(const Domain<D>& domain, Real support, const CaseConfig& cfg, int subdivision = 1);

// Vec3 (case coordinates) to the solver's vector type.
template <int D>
Vec<D> to_vec(const Vec3& v) {
  Vec<D> out;
  for (int a = 0; a < D; ++a) out[a] = v[static_cast<std::size_t>(a)];
  return out;
}

}  // namespace df
