// Impermeable walls (walls.impermeable, physics/wall_surface.hpp) on the case that showed
// the leak: the 3-D USGS gate release (cases/usgs_gate_release.yaml), here at dp 0.2 to
// 1.2 s, the gate open and the head in the chute. Without the condition the hopper's
// debris goes into the floor between the wall particles' rows (measured: 28 particles
// below -0.3 dp, the lowest at -3.2 dp; docs/validation.md, "Debris leaks into the 3-D
// floor"); with it none is below the floor's face, nor beyond the side walls' faces,
// beyond rounding.
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace df {
namespace {

struct Leak {
  int below = 0;       // debris over the floor below its face z = 0 (1e-9 m: rounding)
  int deep = 0;        // ... below -0.3 dp
  int beside = 0;      // beyond a side wall's face |y| = 1 m
  double lowest = 0;   // the lowest, in dp
  std::uint64_t held = 0;
};

Leak run(bool impermeable) {
  const CaseConfig cfg =
      test::load_case(test::source_path("cases/usgs_gate_release.yaml"),
                      {"dimension=3", "dp=0.2", "time.end=1.2", std::string("walls.impermeable=") +
                                                                     (impermeable ? "true" : "false")});
  Simulation<3> sim(cfg);
  test::run_until(sim, cfg.time.end);
  const auto& P = sim.particles();
  Leak l;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != Phase::Fluid || P.x[i][0] >= 78) continue;  // the straight chute and the hopper
    const double z = P.x[i][2];
    if (z < -1e-9) ++l.below;
    if (z < -0.3 * cfg.dp) ++l.deep;
    if (std::abs(P.x[i][1]) > 1.0 + 1e-9) ++l.beside;
    l.lowest = std::min(l.lowest, z / cfg.dp);
  }
  const DiagnosticsView d = sim.view().diagnostics;
  for (std::size_t k = 0; k < d.names.size(); ++k)
    if (d.names[k] == "held_at_walls") l.held = static_cast<std::uint64_t>(d.values[k]);
  std::printf("impermeable %s: %d debris below the floor's face (%d below -0.3 dp, lowest %.2f dp), %d beyond the "
              "side walls, %llu held at walls\n",
              impermeable ? "true" : "false", l.below, l.deep, l.lowest, l.beside,
              static_cast<unsigned long long>(l.held));
  return l;
}

TEST(ImpermeableWalls, KeepTheHopperOutOfThe3DFloor) {
  const Leak open = run(false);
  EXPECT_GE(open.deep, 10) << "the case no longer leaks without the condition: this test would not see a leak";
  EXPECT_EQ(open.held, 0u);
  const Leak held = run(true);
  EXPECT_EQ(held.below, 0);
  EXPECT_EQ(held.beside, 0);
  EXPECT_GT(held.held, 0u);
}

}  // namespace
}  // namespace df
