// Erosion at a rate (phase_change.criterion: rate, physics/erosion_by_stress.hpp) against
// Iverson's (2012) jump condition computed by hand: one 0.5 m column of a 12 cm bed (2-D,
// bed-aligned coordinates, the flume's 31 degree gravity) under an imposed load, normal
// stress sigma and shear tau, carried by moving particles slipping at du. Its surface
// falls at
//   E = (tau - tau_s) / (rho_b du),   tau_s = a (1 - B) sigma + k   (Drucker-Prager (3.4)-(3.5),
//                                                                   B the pore water's share)
// and a bed particle is mobilised when the surface reaches its centre, so the eroded depth
// (mobilised layers times dp) is E t within dp/2 at every dp: checked at dp 0.03, 0.015 and
// 0.0075 m (the stress criterion, which fails the layers within d*, fails none at dp 0.03
// for d* < 1.5 cm). Where tau < tau_s nothing erodes; with no slip the surface falls to d*,
// the depth at which the shear reaches the strength, in one step (the slab limit).
#include "physics/erosion_by_stress.hpp"
#include "rheology/formulas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace df {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Vec<2> kGravity(5.0525, -8.4088);
constexpr double kWidth = 0.5, kBed = 0.12;

// One column of the bed grid: [0, 0.5) m, its bed's top at 0.12 m.
struct OneColumn {
  std::vector<Real> top{kBed};
  std::size_t cells() const { return 1; }
  int cell_of(const Vec<2>& x) const { return x[0] >= 0 && x[0] < kWidth ? 0 : -1; }
  Real footprint(int) const { return kWidth; }
  const std::vector<Real>& initial_height() const { return top; }
};

Material bed_material(double saturation) {
  MaterialConfig c;
  c.name = "bed";
  c.density = 1650;
  c.flow = HBP{};
  c.nu = 0.02;
  c.yield = DruckerPrager::make(40, 1);
  SedimentConfig sed;
  sed.saturation = saturation;
  sed.saturated_density = 1650;  // the same density wet or dry
  sed.lambda_max = 0.98;
  c.sediment = sed;
  return Material::from_config(c, 30.0);  // the pore water's sound speed the bed's: B = S rho_w / rho_b
}

struct Load {
  double sigma, tau;            // Pa, on the column
  std::vector<double> speeds;   // the bearing particles' slip speeds, equal shares of the load
};

struct Column {
  Particles<2> P;
  std::vector<Vec<2>> force;
  std::size_t bed_particles = 0;
};

Column make_column(double dp, const Load& load) {
  Column c;
  const int nx = static_cast<int>(std::lround(kWidth / dp)), nz = static_cast<int>(std::lround(kBed / dp));
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i)
      c.P.push_back(Vec<2>((i + 0.5) * dp, (k + 0.5) * dp), Vec<2>::Zero(), 1650, 1650 * dp * dp, 0,
                    Phase::SedimentStatic);
  c.bed_particles = c.P.size();
  const double share = 1.0 / static_cast<double>(load.speeds.size());
  for (std::size_t j = 0; j < load.speeds.size(); ++j) {
    c.P.push_back(Vec<2>((static_cast<double>(j) + 0.5) * dp, kBed + 0.5 * dp), Vec<2>(load.speeds[j], 0), 2000,
                  2000 * dp * dp, 1, Phase::Fluid);
  }
  c.P.at_rest.assign(c.P.size(), 0.0);
  c.force.assign(c.P.size(), Vec<2>::Zero());
  for (std::size_t j = c.bed_particles; j < c.P.size(); ++j)
    c.force[j] = Vec<2>(load.tau * kWidth * share, load.sigma * kWidth * share);
  return c;
}

// The eroded depth after t (mobilised layers times dp), the load held fixed.
double eroded_depth(double dp, const Load& load, double saturation, double t, double dt, double failure_time = 0) {
  Column c = make_column(dp, load);
  const std::vector<Material> materials{bed_material(saturation), bed_material(0)};
  ErosionByStress<2> erosion;
  std::vector<std::uint8_t> out;
  std::size_t mobilised = 0;
  const int steps = static_cast<int>(std::lround(t / dt));
  for (int s = 0; s < steps; ++s) {
    erosion.erode(c.P, materials, OneColumn{}, c.force, kGravity, dp, dt, failure_time, c.P.at_rest, out);
    for (std::size_t i = 0; i < c.bed_particles; ++i)
      if (out[i]) {
        c.P.phase[i] = Phase::SedimentMobile;
        ++mobilised;
      }
  }
  const double row = std::lround(kWidth / dp);
  return static_cast<double>(mobilised) / row * dp;
}

double strength(double sigma, double saturation) {
  const auto dp = rheology::drucker_prager(40 * kDeg, 1);
  const double B = saturation * 1000.0 / 1650.0;
  return dp.a * (1 - B) * sigma + dp.k;
}

// E for a load on the fresh surface (sigma0 = 0 there)
double rate(const Load& l, double saturation, double du) {
  return (l.tau - strength(l.sigma, saturation)) / (1650 * du);
}

TEST(ErosionRate, DepthIsTheRateIntegratedAtEveryResolution) {
  const Load load{2500, 2700, {5.0}};  // excess 336 Pa: E = 4.08 cm/s, d* = 7.0 cm
  const double E = rate(load, 0, 5.0), t = 2.0;
  EXPECT_NEAR(E, 0.0408, 2e-4);
  for (double dp : {0.03, 0.015, 0.0075}) {
    const double depth = eroded_depth(dp, load, 0, t, 1e-3);
    std::printf("dp %.4f m: eroded %.4f m, E t = %.4f m\n", dp, depth, E * t);
    EXPECT_NEAR(depth, E * t, 0.5 * dp + 1e-9);
  }
}

TEST(ErosionRate, SlipSpeedIsTheBearingParticlesTractionWeightedMean) {
  // two particles bearing equal shares at 3 and 7 m/s: du = 5, as one at 5 m/s
  const Load two{2500, 2700, {3.0, 7.0}};
  const double E = rate(two, 0, 5.0);
  const double depth = eroded_depth(0.0075, two, 0, 2.0, 1e-3);
  EXPECT_NEAR(depth, E * 2.0, 0.5 * 0.0075 + 1e-9);
}

TEST(ErosionRate, WetBedErodesByItsPoreWatersShare) {
  // S = 1: the pore water takes B = 1000 / 1650 of the load added since the start; at the
  // surface eroded to depth e that is sigma - rho_b g_n e (its overburden went), so
  //   tau_s(e) = a (sigma - B (sigma - rho_b g_n e)) + k,   de/dt = (A - C e) / (rho_b du)
  // with A = tau - a (1 - B) sigma - k, C = a B rho_b g_n: e = A/C (1 - exp(-C t / (rho_b du)))
  const Load load{2500, 1200, {6.0}};
  EXPECT_LT(rate(load, 0.0, 6.0), 0.0);  // the same load does not erode the dry bed
  EXPECT_EQ(eroded_depth(0.0075, load, 0.0, 0.5, 1e-3), 0.0);
  const double a = rheology::drucker_prager(40 * kDeg, 1).a, B = 1000.0 / 1650.0;
  const double A = load.tau - strength(load.sigma, 1.0), C = a * B * 1650 * 8.4088;
  const double t = 1.0, expected = A / C * (1 - std::exp(-C * t / (1650 * 6.0)));
  EXPECT_GT(A, 0.0);
  for (double dp : {0.015, 0.0075}) {
    const double depth = eroded_depth(dp, load, 1.0, t, 1e-3);
    std::printf("wet bed, dp %.4f m: eroded %.4f m in %.1f s, the formula %.4f m (E t at the start %.4f m)\n", dp,
                depth, t, expected, A / (1650 * 6.0) * t);
    EXPECT_NEAR(depth, expected, 0.5 * dp + 1e-9);
  }
}

TEST(ErosionRate, BelowTheStrengthNothingErodesAboveItDoes) {
  const double sigma = 2500, tau_s = strength(sigma, 0);
  EXPECT_EQ(eroded_depth(0.0075, Load{sigma, 0.99 * tau_s, {5.0}}, 0, 2.0, 1e-3), 0.0);
  const Load above{sigma, 1.05 * tau_s, {5.0}};  // E = 7.2 mm/s
  const double depth = eroded_depth(0.0075, above, 0, 2.0, 1e-3);
  EXPECT_GT(depth, 0.0);
  EXPECT_NEAR(depth, rate(above, 0, 5.0) * 2.0, 0.5 * 0.0075 + 1e-9);
}

TEST(ErosionRate, FailureTimeDelaysTheStart) {
  const Load load{2500, 2700, {5.0}};
  const double E = rate(load, 0, 5.0);
  const double depth = eroded_depth(0.0075, load, 0, 2.0, 1e-3, 0.5);
  EXPECT_NEAR(depth, E * 1.5, 0.5 * 0.0075 + E * 1e-3 + 1e-9);
}

TEST(ErosionRate, WithoutSlipTheSurfaceFallsToTheFailureDepthAtOnce) {
  // du = 0: the surface falls by d* = excess / (rho_b (a g_n - g_t)) in one step
  const Load load{2500, 2700, {0.0}};
  const auto c = rheology::drucker_prager(40 * kDeg, 1);
  const double d_star = (2700 - strength(2500, 0)) / (1650 * (c.a * 8.4088 - 5.0525));
  EXPECT_NEAR(d_star, 0.0705, 5e-4);
  const double dp = 0.0075;
  const double depth = eroded_depth(dp, load, 0, 1e-3, 1e-3);  // one step
  EXPECT_NEAR(depth, d_star, 0.5 * dp + 1e-9);
}

}  // namespace
}  // namespace df
