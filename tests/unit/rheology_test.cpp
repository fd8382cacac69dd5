// Constitutive laws in isolation against their formulas: HBP in simple shear, the
// plateau (3.6), Drucker-Prager (3.5), softening (3.9), the pore-pressure ratio and
// the phase-change rule.
#include "physics/material.hpp"
#include "physics/pair_terms.hpp"
#include "physics/phase_change.hpp"
#include "rheology/formulas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace df {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Simple shear du_x/dz = g in 3-D: D has D_xz = D_zx = g/2, the equivalent shear rate
// is g, and the shear stress tau_xz = mu_eff g = tau_y (1 - exp(-m g)) + K g^n.
TEST(Rheology, SimpleShearStressIsHerschelBulkleyPapanastasiou) {
  for (double n : {1.0, 0.5, 1.4}) {
    for (double g : {1e-4, 0.01, 0.3, 5.0, 120.0}) {
      Mat<3> L = Mat<3>::Zero();
      L(0, 2) = g;  // (grad u)_xz = du_x / dz
      const Mat<3> Dm = terms::deviatoric_strain_rate<3>(L);
      const double rate = terms::equivalent_shear_rate<3>(Dm, L.trace());
      EXPECT_NEAR(rate, g, 1e-12 * g);
      const double tau_y = 35.0, K = 20.0, m = 100.0;
      const double mu = rheology::effective_viscosity(rate, tau_y, K, m, n);
      const double tau_xz = 2.0 * mu * Dm(0, 2);
      const double expect = tau_y * (1 - std::exp(-m * g)) + K * std::pow(g, n);
      EXPECT_NEAR(tau_xz, expect, 1e-10 * expect) << "g = " << g << ", n = " << n;
      EXPECT_NEAR(rheology::simple_shear_stress(g, tau_y, K, m, n), expect, 1e-10 * expect);
    }
  }
}

TEST(Rheology, TwoDimensionalSimpleShearRate) {
  Mat<2> L = Mat<2>::Zero();
  L(0, 1) = 3.0;
  const Mat<2> Dm = terms::deviatoric_strain_rate<2>(L);
  EXPECT_NEAR(terms::equivalent_shear_rate<2>(Dm, L.trace()), 3.0, 1e-12);
  // pure compression in 2-D: the out-of-plane deviator counts (tr/3 each)
  L = Mat<2>::Identity();
  const Mat<2> Dc = terms::deviatoric_strain_rate<2>(L);
  EXPECT_NEAR(terms::equivalent_shear_rate<2>(Dc, L.trace()), std::sqrt(2.0 * (2.0 / 9 + 4.0 / 9)), 1e-12);
}

// (3.6): as the shear rate goes to zero, mu_eff tends to m tau_y (+ K for n = 1).
TEST(Rheology, PlateauViscosityAtRest) {
  const double tau_y = 35.0, K = 33.0, m = 100.0;
  EXPECT_NEAR(rheology::effective_viscosity(0.0, tau_y, K, m, 1.0), m * tau_y + K, 1e-9);
  EXPECT_NEAR(rheology::effective_viscosity(1e-9, tau_y, K, m, 1.0), m * tau_y + K, 1e-3);
  EXPECT_NEAR(rheology::effective_viscosity(1e-5, tau_y, 0.0, m, 1.0) / (m * tau_y),
              (1 - std::exp(-m * 1e-5)) / (m * 1e-5), 1e-12);
  // and it falls off once m g >> 1: the "mutation" the phase change detects
  EXPECT_LT(rheology::effective_viscosity(1.0, tau_y, 0.0, m, 1.0), 0.011 * m * tau_y);
  EXPECT_DOUBLE_EQ(rheology::papanastasiou_factor(0.0), 1.0);
  EXPECT_NEAR(rheology::papanastasiou_factor(1.0), 1.0 - std::exp(-1.0), 1e-15);
}

// (3.5) with phi = 40 degrees and c = 1 Pa, written with a positive a.
TEST(Rheology, DruckerPragerCoefficients) {
  const rheology::DruckerPragerCoefficients dp = rheology::drucker_prager(40 * kDeg, 1.0);
  const double s = std::sin(40 * kDeg), c = std::cos(40 * kDeg);
  EXPECT_NEAR(dp.a, 2 * std::sqrt(3.0) * s / (3 - s), 1e-15);
  EXPECT_NEAR(dp.k, 2 * std::sqrt(3.0) * c / (3 - s), 1e-15);
  EXPECT_NEAR(dp.a, 0.944625, 1e-6);  // 2 sqrt(3) 0.642788 / 2.357212
  EXPECT_NEAR(dp.k, 1.125760, 1e-6);  // 2 sqrt(3) 0.766044 / 2.357212
  EXPECT_NEAR(rheology::drucker_prager_yield(1000.0, dp), 0.944625 * 1000 + 1.125760, 1e-3);
  EXPECT_NEAR(rheology::drucker_prager_yield(-50.0, dp), dp.k, 1e-15);  // tension: cohesion only
}

// (3.9): tan(phi) = (1 - lambda) tan(phi')
TEST(Rheology, PorePressureSoftening) {
  const double phi = 40 * kDeg;
  EXPECT_NEAR(rheology::softened_friction(phi, 0.0), phi, 1e-15);
  EXPECT_NEAR(std::tan(rheology::softened_friction(phi, 0.5)), 0.5 * std::tan(phi), 1e-14);
  EXPECT_NEAR(rheology::softened_friction(phi, 0.5) / kDeg, 22.7605, 1e-3);
}

TEST(Rheology, PorePressureRatioIsClamped) {
  EXPECT_DOUBLE_EQ(rheology::pore_pressure_ratio(300, 1000, 0.9), 0.3);
  EXPECT_DOUBLE_EQ(rheology::pore_pressure_ratio(990, 1000, 0.9), 0.9);
  EXPECT_DOUBLE_EQ(rheology::pore_pressure_ratio(-5, 1000, 0.9), 0.0);
  EXPECT_DOUBLE_EQ(rheology::pore_pressure_ratio(5, -1000, 0.9), 0.0);
  EXPECT_DOUBLE_EQ(rheology::pore_pressure_ratio(5, 0, 0.9), 0.0);
}

// (3.8) scaled by the saturation: a bed material at density rho has pore pressure
// S C_w^2 rho_w / gamma [(rho / rho_bed)^gamma - 1]; with equal gamma and sound speed
// the ratio to its total pressure is S rho_w / rho_bed.
TEST(Rheology, BedMaterialPorePressureAndYield) {
  MaterialConfig c;
  c.name = "bed";
  c.density = 1650;
  c.flow = HBP{};
  c.nu = 0.02;
  c.yield = DruckerPrager::make(40, 1);
  SedimentConfig sed;
  sed.saturation = 1.0;
  sed.saturated_density = 1750;
  c.sediment = sed;
  const Material m = Material::from_config(c, 30.0);
  EXPECT_DOUBLE_EQ(m.eos.rho0(), 1750.0);  // S = 1: the saturated density
  const double rho = 1760;
  const double p = m.eos.pressure(rho);
  const double ppw = m.pore_pressure(rho);
  EXPECT_NEAR(ppw, 30.0 * 30.0 * 1000 / 7 * (std::pow(rho / 1750, 7) - 1), 1e-9 * ppw);
  const double lambda = rheology::pore_pressure_ratio(ppw, p, m.lambda_max);
  EXPECT_NEAR(lambda, 1000.0 / 1750.0, 1e-12);
  // unsoftened and softened Drucker-Prager
  EXPECT_NEAR(m.yield_stress(p, lambda, false), 0.944625 * p + 1.125760, 1e-3);
  const rheology::DruckerPragerCoefficients soft =
      rheology::drucker_prager(rheology::softened_friction(40 * kDeg, lambda), 1.0);
  EXPECT_NEAR(m.yield_stress(p, lambda, true), soft.a * p + soft.k, 1e-9);
  EXPECT_LT(m.yield_stress(p, lambda, true), 0.6 * m.yield_stress(p, lambda, false));
  // who is softened: a yielding particle with pore pressure and debris in its support;
  // with softening: yielding, also one without debris
  EXPECT_TRUE(m.softens(true, 1, lambda));
  EXPECT_FALSE(m.softens(true, 0, lambda));
  EXPECT_FALSE(m.softens(false, 3, lambda));
  EXPECT_FALSE(m.softens(true, 3, 0.0));
  c.sediment->softening = Softening::Yielding;
  const Material mixed = Material::from_config(c, 30.0);
  EXPECT_TRUE(mixed.softens(true, 0, lambda));
  EXPECT_FALSE(mixed.softens(false, 0, lambda));
  c.sediment->softening = Softening::WithDebris;
  // half saturated: the reference density and the ratio follow S
  c.sediment->saturation = 0.5;
  const Material half = Material::from_config(c, 30.0);
  EXPECT_DOUBLE_EQ(half.eos.rho0(), 1700.0);
  EXPECT_NEAR(rheology::pore_pressure_ratio(half.pore_pressure(1710), half.eos.pressure(1710), 0.9), 0.5 * 1000 / 1700,
              1e-12);
  // dry: no pore pressure
  c.sediment->saturation = 0.0;
  EXPECT_DOUBLE_EQ(Material::from_config(c, 30.0).pore_pressure(1700), 0.0);
}

TEST(Rheology, MohrCoulombForDebris) {
  EXPECT_DOUBLE_EQ(rheology::mohr_coulomb(1000, std::tan(40 * kDeg), 0), 1000 * std::tan(40 * kDeg));
  EXPECT_DOUBLE_EQ(rheology::mohr_coulomb(-100, std::tan(40 * kDeg), 2.0), 2.0);
}

TEST(PhaseChangeRule, BothDirections) {
  PhaseChangeConfig cfg;
  cfg.rest_speed = 0.01;
  cfg.rest_time = 0.03;
  const PhaseChange rule(cfg);
  double clock = 0;
  EXPECT_EQ(rule.next(Phase::SedimentStatic, true, 0, 0.01, clock), Phase::SedimentMobile);
  EXPECT_EQ(rule.next(Phase::SedimentStatic, false, 0, 0.01, clock), Phase::SedimentStatic);
  // at rest and unyielded: static again once rest_time has passed
  clock = 0;
  EXPECT_EQ(rule.next(Phase::SedimentMobile, false, 0.005 * 0.005, 0.01, clock), Phase::SedimentMobile);
  EXPECT_EQ(rule.next(Phase::SedimentMobile, false, 0.005 * 0.005, 0.01, clock), Phase::SedimentMobile);
  EXPECT_EQ(rule.next(Phase::SedimentMobile, false, 0.005 * 0.005, 0.011, clock), Phase::SedimentStatic);
  EXPECT_EQ(clock, 0.0);
  // moving, or yielded, resets the clock
  clock = 0.025;
  EXPECT_EQ(rule.next(Phase::SedimentMobile, false, 0.02 * 0.02, 0.01, clock), Phase::SedimentMobile);
  EXPECT_EQ(clock, 0.0);
  clock = 0.025;
  EXPECT_EQ(rule.next(Phase::SedimentMobile, true, 0, 0.01, clock), Phase::SedimentMobile);
  EXPECT_EQ(clock, 0.0);
  EXPECT_EQ(rule.next(Phase::Fluid, false, 0, 1.0, clock), Phase::Fluid);
  EXPECT_EQ(rule.next(Phase::Boundary, true, 0, 1.0, clock), Phase::Boundary);
}

}  // namespace
}  // namespace df

namespace df {
namespace {

// The yield test: uncapped, mu_eff g >= 0.8 tau_y is m g > 1.61 (the viscosity has
// halved from its plateau); capped, slow creep under a stress below yield is not yielded.
TEST(Rheology, YieldTest) {
  const double tau_y = 1000, m = 100, K = 33;
  const double g_half = 1.5936 / m;  // (1 - exp(-x))/x = 0.5
  EXPECT_NEAR(rheology::papanastasiou_factor(m * g_half), 0.5, 1e-4);
  for (double g : {0.5 * g_half, 0.9 * g_half}) {
    const double mu = rheology::effective_viscosity(g, tau_y, K, m, 1.0);
    EXPECT_FALSE(rheology::is_yielded(mu * g, tau_y, 0.8, g)) << g;
  }
  for (double g : {1.1 * g_half, 10 * g_half, 1000 * g_half}) {
    const double mu = rheology::effective_viscosity(g, tau_y, K, m, 1.0);
    EXPECT_TRUE(rheology::is_yielded(mu * g, tau_y, 0.8, g)) << g;
  }
  // capped at 1000 Pa s: creeping at 0.6 1/s carries 600 Pa < tau_y, not yielded; at
  // 5 1/s the cap no longer binds and the stress exceeds tau_y
  const double cap = 1000;
  for (auto [g, expect] : {std::pair{0.6, false}, std::pair{5.0, true}}) {
    const double mu = std::min(rheology::effective_viscosity(g, tau_y, K, m, 1.0), cap);
    EXPECT_EQ(rheology::is_yielded(mu * g, tau_y, 0.8, g), expect) << g;
  }
  EXPECT_FALSE(rheology::is_yielded(0, 0, 0.8, 0.0));  // no yield stress: yielded once sheared
  EXPECT_TRUE(rheology::is_yielded(0, 0, 0.8, 1e-6));
}

}  // namespace
}  // namespace df
