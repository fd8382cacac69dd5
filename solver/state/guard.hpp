// The guard: a one-line diagnosis when the state is blowing up (non-finite values,
// densities outside the band, speeds far above the expected maximum); empty otherwise.
#pragma once

#include "config/case_config.hpp"
#include "core/particles.hpp"
#include "physics/material.hpp"
#include "state/checkpoint_state.hpp"

#include <string>
#include <vector>

namespace df {

template <int D>
std::string guard_violation(const GuardConfig& g, const Particles<D>& P, const std::vector<Material>& materials,
                            Real expected_max_speed, const StepCounters& c);

}  // namespace df
