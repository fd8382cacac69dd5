// The debris's evolving pore pressure in the solver (pore_pressure, rheology/pore_pressure.hpp):
// the released debris starts with hydrostatic pore fluid, sigma' = (1 - rho_f/rho) p, so
// after the first steps its pore-pressure ratio, which the Mohr-Coulomb yield and the
// basal friction use, is rho_f / rho = 1100/2076 = 0.530 on the gate release (tolerance
// 0.005: the pressure moves a little in two steps while sigma' is held, undrained), and
// 1100/1650 = 0.667 with Table 1's density. Later the ratio moves with the pressure
// (undrained loading), the shear (dilatancy) and drainage; the earlier model's constant
// ratio (cases/usgs_gate_release_noslip.yaml) stays 0.95.
//
// The pass takes each column's base from the static bed in it: three columns, a debris
// particle in each, over nothing (the floor), over a dry bed (b = 1) and over a bed whose
// pore water takes half a load (B = 0.5: S = 0.825 with rho_w / rho_0 = 1000 / 1650 and
// equal sound speeds), each particle's sigma' moves by dt times the rates with that b.
#include "physics/pore_pressure_pass.hpp"
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace df {
namespace {

double mean_debris_lambda(const Particles<2>& P) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != Phase::Fluid || P.p[i] < 1000) continue;  // away from the free surface
    sum += P.lambda[i];
    ++n;
  }
  return n ? sum / n : -1;
}

TEST(PorePressure, ReleasedDebrisStartsHydrostatic) {
  for (const char* density : {"2076", "1650"}) {
    const CaseConfig cfg = test::load_case(test::source_path("cases/usgs_gate_release.yaml"),
                                           {"dp=0.1", std::string("materials.debris.density=") + density});
    Simulation<2> sim(cfg);
    for (int k = 0; k < 2; ++k) sim.step();
    const double lambda = mean_debris_lambda(sim.particles());
    std::printf("evolving, rho %s: mean pore-pressure ratio of the debris %.4f at t = %.3f s\n", density, lambda,
                sim.time());
    EXPECT_NEAR(lambda, 1100.0 / std::stod(density), 0.005);
  }

  const CaseConfig constant = test::load_case(test::source_path("cases/usgs_gate_release_noslip.yaml"), {"dp=0.1"});
  Simulation<2> sim2(constant);
  for (int k = 0; k < 2; ++k) sim2.step();
  EXPECT_NEAR(mean_debris_lambda(sim2.particles()), 0.95, 1e-12);
}

// Segregation (pore_pressure.segregation, physics/segregation_pass.hpp) on the gate
// release at dp 0.2 to 3 s: the coarse grains are carried to the front and leave the
// tail, their amount sum m chi is kept (to round-off), chi stays in [0, 1]; without
// segregation chi is not carried at all.
TEST(PorePressure, SegregationCarriesCoarseGrainsToTheFront) {
  const std::vector<std::string> set = {"dp=0.2", "materials.debris.yield.pore_pressure_ratio=0",
                                        "materials.debris.pore_pressure.column=0.5",
                                        "materials.debris.pore_pressure.segregation=1", "walls.slip=coulomb",
                                        "walls.friction_angle=40.7"};
  const CaseConfig cfg = test::load_case(test::source_path("cases/usgs_gate_release.yaml"), set);
  Simulation<2> sim(cfg);
  const auto coarse = [&] {
    double sum = 0;
    const Particles<2>& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.phase[i] == Phase::Fluid) sum += P.mass[i] * P.coarse[i];
    return sum;
  };
  const double start = coarse();
  test::run_until(sim, 3.0);
  ASSERT_EQ(sim.removed_count(), 0u);
  const Particles<2>& P = sim.particles();
  double front = -1e9, back = 1e9;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == Phase::Fluid) {
      front = std::max(front, P.x[i][0]);
      back = std::min(back, P.x[i][0]);
      ASSERT_GE(P.coarse[i], 0.0);
      ASSERT_LE(P.coarse[i], 1.0);
    }
  double head = 0, tail = 0;
  int nh = 0, nt = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != Phase::Fluid) continue;
    if (P.x[i][0] > front - 2.0) head += P.coarse[i], ++nh;
    if (P.x[i][0] < back + 0.25 * (front - back)) tail += P.coarse[i], ++nt;
  }
  head /= nh;
  tail /= nt;
  std::printf("front at %.1f m: chi in its last 2 m %.3f, in the rear quarter %.3f (start 0.5); sum m chi %.9g -> %.9g\n",
              front, head, tail, start, coarse());
  EXPECT_NEAR(coarse(), start, 1e-9 * start);
  EXPECT_GT(head, 0.8);
  EXPECT_LT(tail, 0.45);

  // without segregation (the case has it: switched off here) the coarse fraction is not carried
  const CaseConfig off = test::load_case(test::source_path("cases/usgs_gate_release.yaml"),
                                         {"dp=0.2", "materials.debris.pore_pressure.segregation=0"});
  Simulation<2> sim0(off);
  for (int k = 0; k < 10; ++k) sim0.step();
  for (std::size_t i = 0; i < sim0.particles().size(); ++i) ASSERT_EQ(sim0.particles().coarse[i], 0.0);
}

TEST(PorePressure, PassTakesEachColumnsBaseFromItsStaticBed) {
  Domain<2> dom;
  dom.lo = Vec<2>(0.0, -0.5);
  dom.hi = Vec<2>(1.5, 1.0);
  std::vector<Material> mats(3);
  mats[0].pore = PorePressureConfig{};
  for (int k : {1, 2}) {
    mats[k].bed = true;
    mats[k].eos = Tait(1650, 30, 7);
    mats[k].water = Tait(1000, 30, 7);
    mats[k].lambda_max = 0.98;
  }
  mats[1].saturation = 0;      // dry
  mats[2].saturation = 0.825;  // B = 0.825 x 1000 / 1650 = 0.5
  ASSERT_NEAR(mats[2].load_transfer(), 0.5, 1e-12);
  Particles<2> P;
  const double rho = 2076, dp = 0.05, h = 0.2;
  for (int c = 0; c < 3; ++c) {
    const double x = 0.25 + 0.5 * c;  // column c of 0.5 m
    P.push_back(Vec<2>(x, 0.1), Vec<2>::Zero(), rho, rho * h * 0.5, 0, Phase::Fluid);  // the column's depth h
    if (c > 0) P.push_back(Vec<2>(x, -0.05), Vec<2>::Zero(), 1650, 1650 * dp * dp, c, Phase::SedimentStatic);
  }
  P.resize_derived();
  const double p = 2000, sigma = 100, dt = 1e-3;
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.p[i] = p;
    P.sigma_eff[i] = sigma;
    P.solid_frac[i] = 0.61;
  }
  std::vector<Real> depth;
  pore_pressure_pass(P, mats, dom, dp, dt, depth);
  const double bs[] = {0.0, 1.0, 0.5};  // b of columns 0, 1, 2
  int seen = 0;
  double after[3] = {0, 0, 0};
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != Phase::Fluid) continue;
    const int c = static_cast<int>(P.x[i][0] / 0.5);
    const pore::Rates r = pore::rates(*mats[0].pore, sigma, 0.61, p, rho, 0.0, h, 0.0, bs[c]);
    EXPECT_NEAR(P.sigma_eff[i], sigma + dt * r.sigma, 1e-12 * sigma) << "column " << c;
    after[c] = P.sigma_eff[i];
    ++seen;
  }
  EXPECT_EQ(seen, 3);
  EXPECT_GT(after[1], after[2]);  // the dry bed's column drains the fastest, the floor's the slowest
  EXPECT_GT(after[2], after[0]);
}

}  // namespace
}  // namespace df
