// Water at rest in a tank (cases/hydrostatic_tank_2d.yaml). After 1.5 s (about 10
// periods of the slowest acoustic mode across the tank) the pressure near the bottom
// is within 5 % of rho g H, the velocities are small and no particle has passed the
// walls.
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace df {
namespace {

TEST(Hydrostatic, PressureAtTheBottomAfterSettling) {
  const CaseConfig cfg = test::load_case(test::source_path("cases/hydrostatic_tank_2d.yaml"));
  Simulation<2> sim(cfg);
  const double H = 0.3, W = 0.4, rho0 = 1000, g = 9.81, dp = cfg.dp;
  test::run_until(sim, cfg.time.end);
  const auto& P = sim.particles();

  double vmax = 0, p_sum = 0, expect_sum = 0;
  int bottom = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != Phase::Fluid) continue;
    const auto& x = P.x[i];
    EXPECT_GT(x[0], 0.0) << "through the left wall";
    EXPECT_LT(x[0], W) << "through the right wall";
    EXPECT_GT(x[1], 0.0) << "through the bottom";
    vmax = std::max(vmax, P.v[i].norm());
    // the two lowest layers, away from the side walls' corners
    if (x[1] < 2 * dp && x[0] > 3 * dp && x[0] < W - 3 * dp) {
      p_sum += P.p[i];
      expect_sum += rho0 * g * (H - x[1]);
      ++bottom;
    }
  }
  ASSERT_GT(bottom, 50);
  const double ratio = p_sum / expect_sum;
  std::printf("bottom pressure / (rho g (H - z)) = %.4f over %d particles; max speed %.3g m/s (%.3g sqrt(gH))\n", ratio,
              bottom, vmax, vmax / std::sqrt(g * H));
  EXPECT_NEAR(ratio, 1.0, 0.05);
  EXPECT_LT(vmax, 0.02 * std::sqrt(g * H));  // small: 2 % of the long-wave speed
  EXPECT_EQ(sim.removed_count(), 0u);
}

}  // namespace
}  // namespace df
