// Erosion decided by stress (phase_change.criterion: stress, physics/erosion_by_stress.hpp)
// against the infinite-slope balance computed by hand from each case's inputs:
// Counted: the bed particles that have been mobilised at some time (some redeposit later).
// - a bed loaded by debris at rest holds where its shear at the base is below its
//   Drucker-Prager strength and fails where it is above (cases/loaded_bed_slope_2d.yaml),
//   bare beds too (cases/static_bed_slope_2d.yaml: phi = 40 holds, 25 fails);
// - a wet bed under debris at rest fails to the depth d* where the shear reaches the
//   strength on the effective stress (cases/bed_failure_depth_2d.yaml), within 1.5 dp;
// - the failed depth moves by less than one particle layer when the flow laws' cap
//   mu_max is doubled (measured: not at all);
// - with the rate criterion the loaded bed holds below its strength at the surface (0.375)
//   and erodes above it (1.113: its top layer, 20 of 240 particles).
#include "rheology/formulas.hpp"
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

namespace df {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const double g_t = 5.0525, g_n = 8.4088;  // the cases' gravity along and into the bed

struct Outcome {
  std::size_t mobile = 0;  // bed particles mobilised (static -> mobile) at some time in the run
  double dp = 0;
  std::size_t row = 0;  // bed particles per row
};

template <int D = 2>
Outcome run(const std::string& file, const std::vector<std::string>& overrides, double t_end) {
  const CaseConfig cfg = test::load_case(test::source_path(file), overrides);
  Simulation<D> sim(cfg);
  Outcome o;
  std::set<std::uint32_t> mobilised;  // the bed particles that have been mobile (ids)
  test::run_until(sim, t_end, [&](const Simulation<D>& s) {
    if (s.last_step().mobilised == 0) return;
    const Particles<D>& P = s.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.phase[i] == Phase::SedimentMobile) mobilised.insert(P.id[i]);
  });
  o.mobile = mobilised.size();
  o.dp = cfg.dp;
  const Particles<D>& P = sim.particles();
  double lo = 1e9;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (is_sediment(P.phase[i])) lo = std::min(lo, P.x0[i][D - 1]);
  for (std::size_t i = 0; i < P.size(); ++i)
    if (is_sediment(P.phase[i]) && std::abs(P.x0[i][D - 1] - lo) < 1e-9) ++o.row;
  return o;
}

// tau / strength at depth d below the bed's top under debris h_d thick (equal densities,
// dry bed): g_t (h_d + d) / (a g_n (h_d + d) + k / rho).
double dry_ratio(double phi_deg, double cohesion, double h_d, double d) {
  const auto dp = rheology::drucker_prager(phi_deg * kDeg, cohesion);
  const double rho = 1650;
  return g_t * rho * (h_d + d) / (dp.a * g_n * rho * (h_d + d) + dp.k);
}

TEST(ErosionByStress, LoadedBedHoldsOrFailsAsItsStrengthSays) {
  const char* file = "cases/loaded_bed_slope_2d.yaml";
  const double H = 0.12, base = H - 0.005;  // the bed and its deepest particle's depth
  struct Load {
    double h_d;
    double ratio;
  };
  for (const Load& l : {Load{0.05, dry_ratio(15, 725, 0.05, base)}, Load{0.30, dry_ratio(15, 725, 0.30, base)}}) {
    const std::string top = "geometry.2.box.max=[0.2," + std::to_string(H + l.h_d) + "]";
    const Outcome o = run(file, {top}, 0.1);
    std::printf("debris %.2f m: shear / strength at the base %.3f, %zu of %zu bed particles mobile\n", l.h_d,
                l.ratio, o.mobile, 12 * o.row);
    if (l.ratio < 1)
      EXPECT_EQ(o.mobile, 0u) << "a bed loaded below its strength must hold";
    else
      EXPECT_EQ(o.mobile, 12 * o.row) << "above its strength at every depth, the whole bed fails";
  }
  // the light load is below the strength, the heavy one above (the test covers both sides)
  EXPECT_LT(dry_ratio(15, 725, 0.05, base), 0.9);
  EXPECT_GT(dry_ratio(15, 725, 0.30, base), 1.1);
}

// The rate criterion (phase_change.criterion: rate) on the same loads: below the strength
// nothing moves; above it the surface erodes, and the layer it mobilises then loads the bed
// below only through its own friction (with its pore pressure: a weak plane), so the bed
// under debris at rest loses its top layer and no more, where the stress criterion fails the
// whole slab above d* at once (docs/model.md, "Erosion at a rate").
TEST(ErosionByStress, RateCriterionHoldsBelowTheStrengthAndErodesAboveIt) {
  const char* file = "cases/loaded_bed_slope_2d.yaml";
  const double H = 0.12;
  for (double h_d : {0.05, 0.30}) {
    const std::string top = "geometry.2.box.max=[0.2," + std::to_string(H + h_d) + "]";
    const Outcome o = run(file, {top, "phase_change.criterion=rate"}, 0.1);
    const double ratio = dry_ratio(15, 725, h_d, 0.0);  // at the surface
    std::printf("rate criterion, debris %.2f m: shear / strength at the surface %.3f, %zu of %zu mobile\n", h_d,
                ratio, o.mobile, 12 * o.row);
    if (ratio < 1)
      EXPECT_EQ(o.mobile, 0u) << "a bed loaded below its strength must hold";
    else
      EXPECT_GE(o.mobile, o.row) << "a bed loaded above its strength at the surface erodes";
  }
  EXPECT_LT(dry_ratio(15, 725, 0.05, 0.0), 0.9);
  EXPECT_GT(dry_ratio(15, 725, 0.30, 0.0), 1.05);
}

TEST(ErosionByStress, BareBedHoldsOnlyWhereItsFrictionExceedsTheSlope) {
  // with no debris the ratio is g_t / (a g_n) (c = 1 Pa): 0.636 at phi = 40, 1.06 at 25
  for (double phi : {40.0, 25.0}) {
    const double ratio = dry_ratio(phi, 1, 0, 0.115);
    const Outcome o = run("cases/static_bed_slope_2d.yaml",
                          {"walls.slip=coulomb", "walls.friction_angle=40", "numerics.boundary=extrapolated",
                           "phase_change.criterion=stress", "materials.bed.yield.phi=" + std::to_string(phi)},
                          0.3);
    std::printf("bare bed, phi = %.0f: ratio at the base %.3f, %zu of %zu mobile\n", phi, ratio, o.mobile, 12 * o.row);
    if (ratio < 1)
      EXPECT_EQ(o.mobile, 0u);
    else
      EXPECT_EQ(o.mobile, 12 * o.row);
  }
}

// d* for the wet bed of cases/bed_failure_depth_2d.yaml: phi' = 40, k = 0, equal densities,
// B = S rho_w / rho_0 (the pore water has the bed's sound speed).
double failure_depth(double h_d, double S) {
  const double a = rheology::drucker_prager(40 * kDeg, 0).a;
  const double B = S * 1000.0 / 1650.0;
  return std::max(0.0, h_d * (g_t - a * (1 - B) * g_n) / (a * g_n - g_t));
}

TEST(ErosionByStress, WetBedFailsToTheDepthTheBalanceGives) {
  const char* file = "cases/bed_failure_depth_2d.yaml";
  struct Load {
    double h_d, S;
  };
  Outcome base;  // the case as it is (0.15 m of debris, S = 1)
  for (const Load& l : {Load{0.15, 1.0}, Load{0.30, 1.0}, Load{0.15, 0.5}}) {
    const std::vector<std::string> set = {"geometry.2.box.max=[0.2," + std::to_string(0.3 + l.h_d) + "]",
                                          "materials.bed.sediment.saturation=" + std::to_string(l.S)};
    const Outcome o = run(file, set, 0.1);
    const double depth = static_cast<double>(o.mobile) / static_cast<double>(o.row) * o.dp;
    const double expected = failure_depth(l.h_d, l.S);
    std::printf("debris %.2f m, S = %.1f: failed to %.3f m, the balance says %.4f m\n", l.h_d, l.S, depth, expected);
    EXPECT_NEAR(depth, expected, 1.5 * o.dp);
    if (l.h_d == 0.15 && l.S == 1.0) base = o;
  }
  // mu_max is a numerical cap: doubled (debris and bed), the failed depth moves by less
  // than one particle layer (one run of the case fewer than a test of its own)
  const Outcome doubled = run(file, {"materials.debris.mu_max=20000", "materials.bed.mu_max=2000"}, 0.1);
  std::printf("mobile bed particles: %zu, with mu_max doubled %zu\n", base.mobile, doubled.mobile);
  EXPECT_GT(base.mobile, 0u);
  EXPECT_LE(std::abs(static_cast<long>(base.mobile) - static_cast<long>(doubled.mobile)), static_cast<long>(base.row))
      << "the failed depth moved by more than one particle layer";
  EXPECT_NEAR(failure_depth(0.15, 1.0), 0.0998, 1e-4);  // the case file's comment
  EXPECT_EQ(failure_depth(0.15, 0.5), 0.0);             // B = 0.303 < 1 - tan31 / a = 0.364
}

TEST(ErosionByStress, WetBedFailsToTheSameDepthIn3D) {
  // cases/bed_failure_depth_3d.yaml: the 2-D case's bed and load, periodic along x and y,
  // dp 0.02 (12 x 12 particles a layer)
  const Outcome o = run<3>("cases/bed_failure_depth_3d.yaml", {}, 0.07);
  const double depth = static_cast<double>(o.mobile) / static_cast<double>(o.row) * o.dp;
  std::printf("3-D: failed to %.3f m (%zu particles a layer), the balance says %.4f m\n", depth, o.row,
              failure_depth(0.15, 1.0));
  EXPECT_EQ(o.row, 144u);
  EXPECT_NEAR(depth, failure_depth(0.15, 1.0), 1.5 * o.dp);
}

}  // namespace
}  // namespace df
