// Coulomb friction on a free-slip bed (walls.slip: coulomb, physics/basal_friction.hpp):
// a debris layer on a 31 degree infinite slope (cases/coulomb_slide_2d.yaml). Its mean
// velocity along the slope after t is a t with
//   a = g (sin 31 - cos 31 tan phi_bed),
// the friction's total being tau_b = p_bed tan(phi_bed) times the bed area whatever the
// layer's internal shear, so the same at every particle spacing. Tolerances: 3 % of a t
// against the formula (the layer starts from rest with the friction mobilised within a
// few slip-speed steps; measured +1.0 % and +1.1 %), 2 % between dp = 0.02 and 0.01 m
// (measured 0.06 %). A bed with phi_bed = 40 deg (tan 40 > tan 31) holds the layer: the
// row on the bed creeps at about the regularisation's slip speed (under 0.03 m/s against
// 1 m/s sliding).
//
// With Voellmy's resistance besides the friction (walls.turbulence xi: tau_b + rho g u^2 /
// xi), the layer's slip on the bed tends to the terminal speed
//   u_t = sqrt(xi h (sin 31 - cos 31 tan phi_bed)),   u(t) = u_t tanh(a t / u_t),
// again at every spacing: xi = 10 m/s^2 with the 0.2 m layer gives u_t = 0.64 m/s, reached
// within 0.4 % by t = 1 s. The formula is for the slip, so the row on the bed is compared
// (the layer shears above it: its mean is g sin 31 h^2 / (3 nu) = 0.067 m/s faster at the
// terminal state, the row's half spacing up 0.005-0.01 m/s). Tolerances as above.
//
// With walls.turbulence_column, Voellmy's term takes the column's depth-averaged speed U
// instead of the particle's slip: the layer's momentum balance is then h dU/dt = h a -
// g U^2 / xi exactly, whatever its shear, so its mean speed (not the row on the bed) tends
// to the same u_t with the same tanh, at every spacing; the row on the bed runs about
// 0.067 m/s (10 %) slower, so the test tells the two laws apart. Tolerances as above.
//
// On a static bed (sediment instead of boundary particles: a Newtonian bed has no phase
// change, so it stays put) the same layer meets Voellmy's term only with
// walls.bed_turbulence (the default); without it the traction is the Coulomb friction alone
// (Iverson's entrainment balance) and the layer accelerates at a, u = a t = 0.996 m/s at
// 0.5 s, where with the term it approaches u_t, 0.586 m/s. Tolerances as above.
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace df {
namespace {

// mass-weighted mean velocity along x (down the slope) of the fluid below y_max (the
// bed-normal coordinate, the last)
template <int D>
double mean_slide_speed(const Particles<D>& P, double y_max = 1e30) {
  double mv = 0, m = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != Phase::Fluid || P.x[i][D - 1] > y_max) continue;
    mv += P.mass[i] * P.v[i][0];
    m += P.mass[i];
  }
  return mv / m;
}

double expected_acceleration(const CaseConfig& cfg) {
  const double tan_phi = std::tan(cfg.walls.friction_angle * std::numbers::pi / 180.0);
  return cfg.gravity[0] - std::abs(cfg.gravity[cfg.dimension - 1]) * tan_phi;  // g sin - g cos tan
}

double slide(const std::string& dp, const std::string& phi, double* expected = nullptr, double* basal = nullptr,
             std::vector<std::string> extra = {}) {
  extra.push_back("dp=" + dp);
  extra.push_back("walls.friction_angle=" + phi);
  const CaseConfig cfg = test::load_case(test::source_path("cases/coulomb_slide_2d.yaml"), extra);
  Simulation<2> sim(cfg);
  test::run_until(sim, cfg.time.end);
  const double u = mean_slide_speed(sim.particles());
  if (basal) *basal = mean_slide_speed(sim.particles(), cfg.dp);  // the row on the bed
  if (expected) {
    const double a = expected_acceleration(cfg);
    if (cfg.walls.turbulence > 0) {  // tanh approach to u_t, the layer 0.2 m deep
      const double g = std::hypot(cfg.gravity[0], cfg.gravity[1]);
      const double ut = std::sqrt(cfg.walls.turbulence * 0.2 * a / g);
      *expected = ut * std::tanh(a * sim.time() / ut);
    } else {
      *expected = a * sim.time();
    }
  }
  std::printf("dp = %s m, phi_bed = %s deg: mean speed %.4f m/s at t = %.3f s", dp.c_str(), phi.c_str(), u, sim.time());
  if (expected) std::printf(" (formula %.4f m/s)", *expected);
  std::printf("\n");
  return u;
}

TEST(BasalFriction, SlidingLayerAcceleratesAsCoulombSaysAtTwoSpacings) {
  double expected = 0;
  const double coarse = slide("0.02", "20", &expected);
  const double fine = slide("0.01", "20");
  EXPECT_NEAR(coarse, expected, 0.03 * expected);
  EXPECT_NEAR(fine, expected, 0.03 * expected);
  EXPECT_NEAR(fine, coarse, 0.02 * expected);
}

TEST(BasalFriction, VoellmyResistanceGivesTheTerminalSpeedAtTwoSpacings) {
  const std::vector<std::string> voellmy = {"walls.turbulence=10", "time.end=1.0"};
  double expected = 0, coarse = 0, fine = 0;
  slide("0.02", "20", &expected, &coarse, voellmy);
  slide("0.01", "20", nullptr, &fine, voellmy);
  std::printf("slip (the row on the bed): %.4f m/s (dp 0.02), %.4f m/s (dp 0.01)\n", coarse, fine);
  EXPECT_NEAR(coarse, expected, 0.03 * expected);
  EXPECT_NEAR(fine, expected, 0.03 * expected);
  EXPECT_NEAR(fine, coarse, 0.02 * expected);
}

TEST(BasalFriction, VoellmyOnTheDepthAveragedSpeedGivesItsTerminalSpeedAtTwoSpacings) {
  const std::vector<std::string> voellmy = {"walls.turbulence=10", "walls.turbulence_column=0.3", "time.end=1.0"};
  double expected = 0, basal = 0;
  const double coarse = slide("0.02", "20", &expected, &basal, voellmy);
  const double fine = slide("0.01", "20", nullptr, nullptr, voellmy);
  std::printf("mean speed %.4f m/s (dp 0.02), %.4f m/s (dp 0.01); the row on the bed %.4f m/s (dp 0.02)\n", coarse,
              fine, basal);
  EXPECT_NEAR(coarse, expected, 0.03 * expected);
  EXPECT_NEAR(fine, expected, 0.03 * expected);
  EXPECT_NEAR(fine, coarse, 0.02 * expected);
  EXPECT_LT(basal, 0.95 * expected);  // the slip is not what is braked: the layer shears above it
}

TEST(BasalFriction, StaticBedResistsWithVoellmyOnlyWithBedTurbulence) {
  std::vector<std::string> bed = {"geometry.0.kind=sediment", "geometry.0.material=bed",
                                  "materials.bed={density: 1650, viscosity: 1.0, sediment: {saturation: 0}}",
                                  "walls.turbulence=10", "walls.turbulence_column=0.3", "time.end=0.5"};
  double voellmy = 0;
  const double with = slide("0.02", "20", &voellmy, nullptr, bed);
  bed.push_back("walls.bed_turbulence=false");
  const double without = slide("0.02", "20", nullptr, nullptr, bed);
  const CaseConfig cfg = test::load_case(test::source_path("cases/coulomb_slide_2d.yaml"), {"walls.friction_angle=20"});
  const double coulomb = expected_acceleration(cfg) * 0.5;
  std::printf("with Voellmy on the bed %.4f m/s (formula %.4f), without %.4f m/s (a t = %.4f)\n", with, voellmy,
              without, coulomb);
  EXPECT_NEAR(with, voellmy, 0.03 * voellmy);
  EXPECT_NEAR(without, coulomb, 0.03 * coulomb);
}

TEST(BasalFriction, RougherBedHoldsTheLayer) {
  double basal = 0;
  const double u = slide("0.02", "40", nullptr, &basal);
  // the layer still shears under its weight (a Newtonian fluid): rho g sin h^2 / (3 mu) =
  // 0.067 m/s on average; what the bed holds is the row on it, which creeps at about the
  // regularisation's slip speed (0.01 m/s) instead of sliding at 1 m/s
  std::printf("the row on the bed: %.4f m/s\n", basal);
  EXPECT_LT(std::abs(basal), 0.03);
  EXPECT_LT(std::abs(u), 0.1);
}

// The same layer in a channel 0.2 m wide (tests/cases/coulomb_slide_channel_3d.yaml, 3-D,
// dp 0.04): with smooth side walls (side_walls: smooth) they take no friction and the
// layer slides at the unbounded bed's a (tolerance 3 %, as above; measured +0.4 %); with
// rough ones (the walls' friction) they brake it. The hand estimate with the layer's
// hydrostatic lateral pressure is (1 + h/w) = 2 times the floor's friction, which would
// hold it; the model slides at about a quarter of a t (0.24 m/s at 0.5 s: where floor and
// side wall meet, a particle takes the two as one surface with their summed normal, sqrt 2
// of the area the two carry), so the test asks only that the rough walls take more than
// half the speed away.
double channel_slide(const std::string& side_walls, double* expected) {
  const CaseConfig cfg = test::load_case(test::case_path("coulomb_slide_channel_3d.yaml"),
                                         {"geometry.0.channel.side_walls=" + side_walls});
  Simulation<3> sim(cfg);
  test::run_until(sim, cfg.time.end);
  const double u = mean_slide_speed(sim.particles());
  *expected = expected_acceleration(cfg) * sim.time();
  std::printf("side walls %s: mean speed %.4f m/s at t = %.3f s (the floor's Coulomb alone: %.4f m/s)\n",
              side_walls.c_str(), u, sim.time(), *expected);
  return u;
}

TEST(BasalFriction, SmoothSideWallsTakeNoFrictionRoughOnesBrake) {
  double expected = 0;
  const double smooth = channel_slide("smooth", &expected);
  const double rough = channel_slide("rough", &expected);
  EXPECT_NEAR(smooth, expected, 0.03 * expected);
  EXPECT_LT(rough, 0.5 * expected);
}

}  // namespace
}  // namespace df
