// materials.X.tension_cutoff (physics/material.hpp): a cohesionless material's pressure
// enters the momentum equation as max(p, 0). Two blocks moving apart at 0.5 m/s each
// (tests/cases/two_blocks_apart_2d.yaml, no gravity, no walls): their contact stretches,
// its density and pressure fall below the reference, and the tension pulls the blocks
// back; with the cutoff nothing can push or pull (no pressure is positive, and the
// artificial viscosity acts on approaching pairs only), so every particle keeps its
// velocity exactly. Without the cutoff the separation speed falls by more than 10 % in
// 0.03 s (to 0.77 m/s; the contact's lowest pressure is about -6 kPa).
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace df {
namespace {

struct Outcome {
  double separation_speed = 0;  // mean v_x of the right block minus that of the left
  double max_change = 0;        // largest |v - v0| of a particle
  double min_pressure = 0;
};

Outcome pull_apart(bool cutoff) {
  const CaseConfig cfg = test::load_case(test::source_path("tests/cases/two_blocks_apart_2d.yaml"),
                                         {std::string("materials.grain.tension_cutoff=") + (cutoff ? "true" : "false")});
  Simulation<2> sim(cfg);
  Outcome out;
  test::run_until(sim, cfg.time.end, [&](const Simulation<2>& s) {
    for (double p : s.particles().p) out.min_pressure = std::min(out.min_pressure, p);
  });
  const auto& P = sim.particles();
  double right = 0, left = 0;
  int n_right = 0, n_left = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double v0 = P.x0[i][0] > 0 ? 0.5 : -0.5;  // the block it started in
    out.max_change = std::max(out.max_change, (P.v[i] - Vec<2>(v0, 0)).norm());
    (P.x0[i][0] > 0 ? right : left) += P.v[i][0];
    ++(P.x0[i][0] > 0 ? n_right : n_left);
  }
  out.separation_speed = right / n_right - left / n_left;
  return out;
}

TEST(TensionCutoff, BlocksPulledApartSeparateFreelyOnlyWithTheCutoff) {
  const Outcome free = pull_apart(true), held = pull_apart(false);
  std::printf("with the cutoff: separation speed %.6f m/s, largest velocity change %.3g m/s; without: %.4f m/s "
              "(lowest pressure %.3g Pa)\n",
              free.separation_speed, free.max_change, held.separation_speed, held.min_pressure);
  EXPECT_LT(held.min_pressure, -1e3);        // the contact did go into tension (about -6 kPa)
  EXPECT_LT(free.max_change, 1e-12);         // nothing acted on any particle
  EXPECT_NEAR(free.separation_speed, 1.0, 1e-12);
  EXPECT_LT(held.separation_speed, 0.9);     // the tension pulled the blocks back
}

}  // namespace
}  // namespace df
