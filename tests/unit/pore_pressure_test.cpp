// The debris's evolving pore pressure (rheology/pore_pressure.hpp) against hand values of
// its formulas, with the SGM values of George & Iverson 2014, Table 2 (the defaults).
#include "physics/segregation_pass.hpp"
#include "rheology/pore_pressure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace df {
namespace {

const PorePressureConfig sgm;  // m0 0.61, m_crit 0.64, k0 2.5e-11, mu_f 0.005, ...

// Where shear neither dilates nor contracts the mixture: m = m_crit / (1 + sqrt(N)), so
// N* = (m_crit/m - 1)^2 and sigma'* = mu_f gdot / N* - rho_s gdot^2 delta^2.
double self_regulated(double m, double gdot) {
  const double N = std::pow(sgm.critical_solid_fraction / m - 1.0, 2);
  return sgm.fluid_viscosity * gdot / N - sgm.grain_density * gdot * gdot * sgm.grain_size * sgm.grain_size;
}

TEST(PorePressure, ShearDrivesTheEffectivePressureToItsSelfRegulatedValue) {
  const double m = 0.61, gdot = 100;
  const double star = self_regulated(m, gdot);  // 2.067 gdot - 0.0027 gdot^2 = 179.7 Pa
  EXPECT_NEAR(star, 179.7, 0.1);
  EXPECT_NEAR(pore::tan_psi(sgm, m, star, gdot), 0.0, 1e-12);
  // below it the mixture dilates (sigma' rises), above it it contracts (sigma' falls)
  EXPECT_GT(pore::tan_psi(sgm, m, 0.5 * star, gdot), 0.0);
  EXPECT_LT(pore::tan_psi(sgm, m, 2.0 * star, gdot), 0.0);
}

TEST(PorePressure, DrainageRelaxesTowardHydrostaticOverTheFirstMode) {
  // at rest (u = 0): dsigma'/dt = (sigma'_d - sigma') / T, T = 4 h^2 alpha mu_f / (pi^2 k)
  const double p = 2000, rho = 2076, h = 0.2, m = 0.61, sigma = 100;
  const double drained = (1 - 1100 / rho) * p;                     // 940.3 Pa
  const double alpha = 0.03 / (m * (sigma + 1000));                // 4.471e-5 1/Pa
  const double k = 2.5e-11 * std::exp((0.6 - m) / 0.04);           // 1.947e-11 m^2
  const double T = 4 * h * h * alpha * 0.005 / (M_PI * M_PI * k);  // 186 s: it hardly drains in a run
  EXPECT_NEAR(drained, 940.3, 0.1);
  EXPECT_NEAR(T, 186.1, 0.1);
  const pore::Rates r = pore::rates(sgm, sigma, m, p, rho, 0.0, h);
  EXPECT_NEAR(r.sigma, (drained - sigma) / T, 1e-9 * std::abs(r.sigma));
  EXPECT_NEAR(r.m, m * alpha * (drained - sigma) / T, 1e-12);  // drainage compacts the mixture
  EXPECT_GT(r.m, 0.0);
}

TEST(PorePressure, DryBedDrainsTheLayerAtBothFacesTowardNoPorePressure) {
  // over a base that drains the share b of the contact (a dry bed: b = 1 - B = 1) the layer
  // drains at both faces, the first mode h^2 alpha mu_f / (pi^2 k) = T / 4 = 46.5 s, and
  // toward sigma' = p (free drainage); b = 0.5 halfway: T / 2.5 toward the mean of the two
  const double p = 2000, rho = 2076, h = 0.2, m = 0.61, sigma = 100;
  const double drained = (1 - 1100 / rho) * p;
  const double alpha = 0.03 / (m * (sigma + 1000));
  const double k = 2.5e-11 * std::exp((0.6 - m) / 0.04);
  const double T = 4 * h * h * alpha * 0.005 / (M_PI * M_PI * k);
  const pore::Rates dry = pore::rates(sgm, sigma, m, p, rho, 0.0, h, 0.0, 1.0);
  EXPECT_NEAR(dry.sigma, (p - sigma) / (T / 4), 1e-9 * dry.sigma);
  EXPECT_NEAR(dry.m, m * alpha * (p - sigma) / (T / 4), 1e-12);
  const pore::Rates half = pore::rates(sgm, sigma, m, p, rho, 0.0, h, 0.0, 0.5);
  EXPECT_NEAR(half.sigma, (0.5 * (drained + p) - sigma) / (T / 2.5), 1e-9 * half.sigma);
  // b = 0, the flume's floor: as before, bit for bit
  const pore::Rates floor = pore::rates(sgm, sigma, m, p, rho, 0.0, h, 0.0, 0.0);
  EXPECT_EQ(floor.sigma, pore::rates(sgm, sigma, m, p, rho, 0.0, h).sigma);
  // b is 1 - B, B the share of a load the bed's pore water takes
  EXPECT_DOUBLE_EQ(pore::base_drainage(0.0), 1.0);
  EXPECT_DOUBLE_EQ(pore::base_drainage(0.98), 1.0 - 0.98);
}

TEST(PorePressure, RatioIsTheFluidsShareOfThePressure) {
  EXPECT_DOUBLE_EQ(pore::ratio(500.0, 2000.0), 0.75);
  EXPECT_DOUBLE_EQ(pore::ratio(0.0, 2000.0), 1.0);
  EXPECT_DOUBLE_EQ(pore::ratio(3000.0, 2000.0), 0.0);
  EXPECT_DOUBLE_EQ(pore::ratio(10.0, 0.0), 0.0);
}

TEST(PorePressure, CoarseFrontDrainsFasterAndToLess) {
  // with segregation: k times 10^(4 (chi - 0.5)) (D-Claw's form), and the pore fluid fills
  // (1 - chi)/(1 - chi_0) of the pores, at most all
  PorePressureConfig c = sgm;
  c.segregation = 1;
  const double m = 0.6;
  EXPECT_DOUBLE_EQ(pore::permeability(c, m, 0.5), 2.5e-11);
  EXPECT_NEAR(pore::permeability(c, m, 1.0), 2.5e-9, 1e-20);
  EXPECT_NEAR(pore::permeability(c, m, 0.25), 2.5e-12, 1e-22);
  EXPECT_DOUBLE_EQ(pore::saturation(c, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(pore::saturation(c, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(pore::saturation(c, 0.75), 0.5);
  EXPECT_DOUBLE_EQ(pore::saturation(c, 1.0), 0.0);
  const double p = 2000, rho = 2076;
  EXPECT_DOUBLE_EQ(pore::drained(c, p, rho, 1.0), p);  // all coarse: no pore fluid to carry weight
  EXPECT_DOUBLE_EQ(pore::drained(c, p, rho, 0.5), pore::drained(sgm, p, rho));
  // off (segregation 0) chi changes nothing
  EXPECT_DOUBLE_EQ(pore::permeability(sgm, m, 1.0), 2.5e-11);
  EXPECT_DOUBLE_EQ(pore::drained(sgm, p, rho, 1.0), (1 - 1100 / rho) * p);
}

// The coarse grains' flux across a face between two columns (physics/segregation_pass.hpp):
// q dt = dt beta U min(h_a, h_b) chi_up (1 - chi_down), upwind: with the flow (U > 0) from
// a to b, 0.01 * 0.5 * 2 * 0.1 * 0.6 * (1 - 0.3) = 4.2e-4; against it, from b to a,
// -0.01 * 0.5 * 2 * 0.1 * 0.3 * (1 - 0.6) = -1.2e-4; nothing leaves a column without coarse
// grains or enters one that has only coarse grains, and nothing crosses in plug flow.
TEST(Segregation, ColumnExchangeIsUpwind) {
  EXPECT_NEAR(coarse_exchange(0.5, 2.0, 0.2, 0.1, 0.6, 0.3, 0.01), 4.2e-4, 1e-15);
  EXPECT_NEAR(coarse_exchange(0.5, -2.0, 0.2, 0.1, 0.6, 0.3, 0.01), -1.2e-4, 1e-15);
  EXPECT_EQ(coarse_exchange(0.5, 2.0, 0.2, 0.1, 0.0, 0.3, 0.01), 0.0);
  EXPECT_EQ(coarse_exchange(0.5, 2.0, 0.2, 0.1, 0.6, 1.0, 0.01), 0.0);
  EXPECT_EQ(coarse_exchange(0.0, 2.0, 0.2, 0.1, 0.6, 0.3, 0.01), 0.0);
}

// A column's beta from its velocity profile (`segregation: profile`): on Gray & Kokelaar's
// profile u = U (alpha + 2 (1 - alpha) z/h), sampled at a lattice's layers z = (k + 1/2) dp
// of a column h = n dp deep, the least-squares slope is the profile's, so beta = 1 - alpha
// to round-off, at any number of layers; a plug gives 0, simple shear on a no-slip bed 1,
// a profile slower at the top (or a column at rest, or one layer) 0.
TEST(Segregation, ColumnBetaIsThatOfItsVelocityProfile) {
  const auto beta = [](double alpha, int layers, double U = 3.0) {
    const double dp = 0.2 / layers, h = layers * dp;
    ColumnProfile c;
    for (int k = 0; k < layers; ++k) {
      const double z = (k + 0.5) * dp;
      c.add(dp * dp, z, U * (alpha + 2 * (1 - alpha) * z / h));
    }
    return c.shear_fraction(h);
  };
  for (int layers : {4, 8, 32}) {
    EXPECT_NEAR(beta(0.9, layers), 0.1, 1e-12) << layers;
    EXPECT_NEAR(beta(0.5, layers), 0.5, 1e-12) << layers;
    EXPECT_NEAR(beta(0.0, layers), 1.0, 1e-12) << layers;
    EXPECT_NEAR(beta(1.0, layers), 0.0, 1e-12) << layers;
    EXPECT_EQ(beta(1.5, layers), 0.0) << layers;  // faster at the bed: clamped
  }
  EXPECT_EQ(beta(0.5, 4, 0.0), 0.0);  // at rest
  EXPECT_EQ(beta(0.5, 1), 0.0);       // one layer: no profile
  // the weights and the z origin do not matter: two particles a layer, the bed at z = 1
  ColumnProfile c;
  for (int k = 0; k < 5; ++k)
    for (double V : {0.01, 0.03}) c.add(V, 1.0 + (k + 0.5) * 0.04, 2.0 * (0.8 + 0.4 * (k + 0.5) / 5));
  EXPECT_NEAR(c.shear_fraction(0.2), 0.2, 1e-12);
}

// A column's vertical sorting (`sorting_length`): the coarse grains rise at w = S d gdot
// with gdot = 2 beta U / h, so a column h deep relaxes to sorted on h / w. With S d = 0.01
// m, beta 0.1, U 10 m/s, h 0.2 m: gdot 10/s, w 0.1 m/s, 2 s; after 0.1 s a mixed column is
// 1 - exp(-0.05) = 0.048771 sorted, one half sorted 1 - 0.5 exp(-0.05); two steps of 0.05 s
// are one of 0.1 s; nothing sorts at rest, in plug flow or in an empty column.
TEST(Segregation, ColumnSortsOnTheRiseTimeOfItsCoarseGrains) {
  EXPECT_NEAR(sorted_after(0.0, 0.1, 0.01, 0.1, 10.0, 0.2), 0.048770575499286, 1e-14);
  EXPECT_NEAR(sorted_after(0.5, 0.1, 0.01, 0.1, -10.0, 0.2), 1.0 - 0.5 * std::exp(-0.05), 1e-15);
  EXPECT_NEAR(sorted_after(sorted_after(0.2, 0.05, 0.01, 0.1, 10.0, 0.2), 0.05, 0.01, 0.1, 10.0, 0.2),
              sorted_after(0.2, 0.1, 0.01, 0.1, 10.0, 0.2), 1e-15);
  EXPECT_EQ(sorted_after(0.3, 0.1, 0.01, 0.1, 0.0, 0.2), 0.3);
  EXPECT_EQ(sorted_after(0.3, 0.1, 0.01, 0.0, 10.0, 0.2), 0.3);
  EXPECT_EQ(sorted_after(0.3, 0.1, 0.01, 0.1, 10.0, 0.0), 0.3);
  EXPECT_EQ(sorted_after(1.0, 0.1, 0.01, 0.1, 10.0, 0.2), 1.0);
}

}  // namespace
}  // namespace df
