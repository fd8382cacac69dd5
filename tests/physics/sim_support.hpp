// Running simulations inside tests.
#pragma once

#include "core/parallel.hpp"
#include "simulation.hpp"
#include "test_support.hpp"

#include <functional>

namespace df::test {

template <int D>
void run_until(Simulation<D>& sim, Real t_end) {
  while (sim.time() < t_end) sim.step();
}

template <int D, class Fn>
void run_until(Simulation<D>& sim, Real t_end, Fn&& each) {
  while (sim.time() < t_end) {
    sim.step();
    each(sim);
  }
}

// The particles after `steps` steps of the case at this many OpenMP threads.
template <int D>
Particles<D> run_with_threads(const CaseConfig& cfg, int threads, int steps) {
  const int before = max_threads();
  set_threads(threads);
  Simulation<D> sim(cfg);
  for (int k = 0; k < steps; ++k) sim.step();
  set_threads(before);
  return sim.particles();
}

}  // namespace df::test
