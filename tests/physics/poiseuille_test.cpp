// Bingham plane Poiseuille flow (cases/bingham_poiseuille_2d.yaml): the steady SPH
// velocity profile (t = 8 s, eight viscous time constants) against the analytic
// Bingham profile, at two resolutions. The
// regularised HBP law of the case (m = 100, mu_max = 2000 Pa s) has a steady profile
// within 0.1 % (L2, relative to the plug speed) of the ideal Bingham one, computed by
// quadrature of tau = G |z|; what the test measures is the SPH error.
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace df {
namespace {

constexpr double G = 1000 * 0.8, H = 0.5, K = 100, TAU_Y = 80;

double bingham(double z) {
  const double z0 = TAU_Y / G;
  const double a = std::max(std::abs(z), z0);
  return G / (2 * K) * (H * H - a * a) - TAU_Y / K * (H - a);
}

struct ProfileError {
  double l2 = 0;    // relative to the plug speed
  double plug = 0;  // mean speed of particles in the plug, relative to the analytic one
};

ProfileError run(double dp, std::vector<std::string> overrides = {}) {
  overrides.push_back("dp=" + std::to_string(dp));
  const CaseConfig cfg = test::load_case(test::source_path("cases/bingham_poiseuille_2d.yaml"), overrides);
  Simulation<2> sim(cfg);
  test::run_until(sim, cfg.time.end);
  const auto& P = sim.particles();
  const double u_plug = bingham(0);
  double se = 0, plug_sum = 0, w_max = 0;
  int n = 0, n_plug = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != Phase::Fluid) continue;
    const double z = P.x[i][1], u = P.v[i][0];
    se += (u - bingham(z)) * (u - bingham(z));
    ++n;
    if (std::abs(z) < 0.8 * TAU_Y / G) {
      plug_sum += u;
      ++n_plug;
    }
    w_max = std::max(w_max, std::abs(P.v[i][1]));
  }
  EXPECT_LT(w_max, 0.02 * u_plug) << "cross-stream velocity";
  ProfileError e;
  e.l2 = std::sqrt(se / n) / u_plug;
  e.plug = plug_sum / n_plug / u_plug;
  std::printf("dp = %.4f: %d particles across, L2 error %.4f of the plug speed, plug speed %.4f of analytic\n", dp,
              static_cast<int>(std::lround(2 * H / dp)), e.l2, e.plug);
  return e;
}

// Measured: L2 0.94 % (20 particles across) and 0.48 % (40 across); plug speed -1.4 %
// and +0.4 %. Tolerances: 2 % and 1 %, the finer smaller, plug within 1 %.
TEST(BinghamPoiseuille, SteadyProfileConvergesToAnalytic) {
  const ProfileError coarse = run(0.05);
  const ProfileError fine = run(0.025);
  EXPECT_LT(coarse.l2, 0.02);
  EXPECT_LT(fine.l2, 0.01);
  EXPECT_LT(fine.l2, coarse.l2);
  EXPECT_NEAR(fine.plug, 1.0, 0.01);
}

// numerics.rheology_update: lagged (mu_eff one evaluation old): the steady profile is the
// same law's, so the coarse run's tolerance holds. Measured: L2 0.94 %, plug -1.4 %, as
// the current update's.
TEST(BinghamPoiseuille, LaggedRheologyKeepsTheSteadyProfile) {
  const ProfileError lagged = run(0.05, {"numerics.rheology_update=lagged"});
  EXPECT_LT(lagged.l2, 0.02);
  EXPECT_NEAR(lagged.plug, 1.0, 0.02);
}

}  // namespace
}  // namespace df
