// The material laws as values (rheology/laws.hpp): evaluate() against the formulas, the
// zero-shear call of a particle with no moving neighbour, and the pore-pressure ratio
// each yield law reports.
#include "physics/material.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace df {
namespace {

TEST(Laws, NewtonianIsItsConsistency) {
  const LawContext c{2.5, 0.8, {}};
  for (double g : {0.0, 1e-3, 10.0}) {
    const RheologyResult r = evaluate(Newtonian{}, NoYield{}, c, {g, 100.0, 0.0, 0});
    EXPECT_EQ(r.mu_eff, 2.5);
    EXPECT_EQ(r.tau_y, 0.0);
    EXPECT_EQ(r.yielded, g > 0);
  }
}

TEST(Laws, HbpWithConstantYieldMatchesTheFormula) {
  const HBP hbp{100, 1, 0};
  const ConstantYield y{35};
  const LawContext c{20, 0.8, {}};
  for (double g : {1e-4, 0.1, 5.0}) {
    const RheologyResult r = evaluate(hbp, y, c, {g, 0.0, 0.0, 0});
    EXPECT_DOUBLE_EQ(r.mu_eff, rheology::effective_viscosity(g, 35, 20, 100, 1));
    EXPECT_EQ(r.tau_y, 35.0);
    EXPECT_EQ(r.yielded, r.mu_eff * g >= 0.8 * 35);
  }
  // the cap binds on the plateau
  const RheologyResult capped = evaluate(HBP{100, 1, 1000}, y, c, {0.0, 0.0, 0.0, 0});
  EXPECT_EQ(capped.mu_eff, 1000.0);
}

// A particle with no moving neighbour is the zero-shear call: the plateau viscosity
// m tau_y + K, not yielded, and (for Mohr-Coulomb) the same pore-pressure ratio as when
// it moves.
TEST(Laws, ZeroShearIsAtRest) {
  const MohrCoulomb mc = MohrCoulomb::make(30, 10, 0.4);
  const LawContext c{5, 0.8, {}};
  const RheologyResult rest = evaluate(HBP{}, mc, c, {0.0, 1000.0, 0.0, 0});
  const double tau_y = 10 + 0.6 * 1000 * std::tan(30 * std::numbers::pi / 180);
  EXPECT_NEAR(rest.tau_y, tau_y, 1e-12);
  EXPECT_NEAR(rest.mu_eff, 100 * tau_y + 5, 1e-9);
  EXPECT_FALSE(rest.yielded);
  EXPECT_EQ(rest.lambda, 0.4);
  EXPECT_EQ(evaluate(HBP{}, mc, c, {50.0, 1000.0, 0.0, 0}).lambda, 0.4);
}

// Drucker-Prager on a bed: softened (3.9) only once yielded with debris around (or with
// sediment.softening: yielding).
TEST(Laws, DruckerPragerSoftensYieldingBed) {
  const DruckerPrager dp = DruckerPrager::make(40, 1);
  const LawContext bed{33, 0.8, {true, false}};
  const RheologyInput moving{10.0, 2000.0, 0.5, 2};
  const RheologyResult r = evaluate(HBP{}, dp, bed, moving);
  ASSERT_TRUE(r.yielded);
  EXPECT_DOUBLE_EQ(r.tau_y, dp.stress(2000, 0.5, true));
  EXPECT_LT(r.tau_y, dp.stress(2000, 0.5, false));
  RheologyInput alone = moving;
  alone.debris_neighbours = 0;
  EXPECT_DOUBLE_EQ(evaluate(HBP{}, dp, bed, alone).tau_y, dp.stress(2000, 0.5, false));
  const LawContext yielding{33, 0.8, {true, true}};
  EXPECT_DOUBLE_EQ(evaluate(HBP{}, dp, yielding, alone).tau_y, dp.stress(2000, 0.5, true));
  // at rest: unyielded, so never softened
  const RheologyResult rest = evaluate(HBP{}, dp, bed, {0.0, 2000.0, 0.5, 2});
  EXPECT_FALSE(rest.yielded);
  EXPECT_DOUBLE_EQ(rest.tau_y, dp.stress(2000, 0.5, false));
}

}  // namespace
}  // namespace df
