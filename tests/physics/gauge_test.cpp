// The flume gauges (diagnostics.gauges; diagnostics/flow_diagnostics.cpp) on a layer at
// rest (tests/cases/gauge_layer_2d.yaml: 0.4 m of debris at 2076 kg/m^3 in a tank, its
// pressure hydrostatic from the start). The basal normal stress sigma must be the
// layer's weight, rho g H = 8147 Pa, at every dp (tolerance 1 %: the layer settles by a
// fraction of a spacing in the first steps, which moves h but not the weight), and the
// basal pore pressure over it the layer's ratio: 0.95 for a constant ratio, rho_f/rho =
// 1100/2076 = 0.530 for the evolving pore pressure's hydrostatic start (tolerance 0.005;
// the start's sigma' comes from the initial pressure, which sits 0.4 % above the weight
// the gauge takes: 0.528), at the start and after 20 steps.
// The wall particles' own pressure, which the gauges read before, is extrapolated from
// the flow to each wall layer's depth, and read 27 % high at dp 0.1 and 15 % at 0.05 here.
#include "core/cell_grid.hpp"
#include "core/neighbour_list_impl.hpp"
#include "diagnostics/flow_diagnostics.hpp"
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace df {
namespace {

double column(const DiagnosticsView& d, const std::string& name) {
  for (std::size_t k = 0; k < d.names.size(); ++k)
    if (d.names[k] == name) return d.values[k];
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// The particles cell-sorted, and their lists (support 2 sqrt(2) dp, no skin).
NeighbourList<2> sorted_with_lists(Particles<2>& P, const Domain<2>& dom, double dp) {
  P.resize_derived();
  const double support = 2 * std::sqrt(2.0) * dp;
  CellGrid<2> grid(dom, support);
  std::vector<std::uint32_t> order;
  grid.sort_order(P.x, order);
  P.permute(order, true);
  NeighbourList<2> nlist(dom, support, 0.0);
  nlist.build(grid, P.x, [](std::size_t) { return false; });
  return nlist;
}

TEST(FlowGauges, BasalStressIsTheWeightAndThePorePressureItsShare) {
  const double rho = 2076, g = 9.81, H = 0.4;
  for (const char* dp : {"0.1", "0.05"}) {
    for (const bool evolving : {false, true}) {
      std::vector<std::string> set = {std::string("dp=") + dp};
      if (evolving)
        set.insert(set.end(), {"materials.debris.yield.pore_pressure_ratio=0", "materials.debris.pore_pressure.column=0.5"});
      Simulation<2> sim(test::load_case(test::source_path("tests/cases/gauge_layer_2d.yaml"), set));
      const double ratio = evolving ? 1100.0 / rho : 0.95;
      const DiagnosticsView start = sim.view().diagnostics;
      if (evolving) {  // (a constant ratio is given to lambda by the first step)
        EXPECT_NEAR(column(start, "pbed_2") / column(start, "sigma_2"), ratio, 0.005) << "dp " << dp << ", at the start";
      }
      for (int k = 0; k < 20; ++k) sim.step();
      const DiagnosticsView d = sim.view().diagnostics;
      const double sigma = column(d, "sigma_2"), pbed = column(d, "pbed_2"), h = column(d, "h_2");
      std::printf("dp %s, %s: h %.4f m, sigma %.1f Pa (rho g H %.1f), pbed/sigma %.4f at the start, %.4f after 20 "
                  "steps (expected %.4f)\n",
                  dp, evolving ? "evolving" : "constant 0.95", h, sigma, rho * g * H,
                  column(start, "pbed_2") / column(start, "sigma_2"), pbed / sigma, ratio);
      EXPECT_NEAR(sigma / (rho * g * H), 1.0, 0.01) << "dp " << dp;
      EXPECT_NEAR(pbed / sigma, ratio, 0.005) << "dp " << dp;
    }
  }
}

// The effective stress at the bed, from a column's own profile: on a 0.4 m lattice layer
// (dp 0.05, 2076 kg/m^3, 9.81 m/s^2, so sigma = 8146.2 Pa) given sigma' by hand, the
// gauge's basal pore pressure must be sigma less sigma' extrapolated to the bed, to
// round-off: a drained profile, sigma' = 0.47 w (w the weight above a particle), gives
// 0.53 sigma; a self-regulated one, sigma' = 300 Pa at every depth, sigma - 300; a mixed
// one, sigma' = 300 + 0.2 w, 0.8 sigma - 300. (The lowest particles alone, 1 - sigma'/w at
// their centres, would read the self-regulated ratio 0.003 low here, and 0.14 low in the
// flume's 0.1 m flow at dp 0.1 with its sigma' of 250 Pa.) On the same layer, the
// reaches (diagnostics.reaches) must hold H x of it upstream of a section at x.
TEST(FlowGauges, EffectiveStressIsTakenAtTheBedAlongTheColumnsProfile) {
  const double dp = 0.05, rho = 2076, g = 9.81, H = 0.4;
  Domain<2> dom;
  dom.lo = Vec<2>(-0.5, -0.5);
  dom.hi = Vec<2>(4.5, 1.0);
  Particles<2> P;
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 80; ++c)
      P.push_back(Vec<2>((c + 0.5) * dp, (r + 0.5) * dp), Vec<2>::Zero(), rho, rho * dp * dp, 0, Phase::Fluid);
  const NeighbourList<2> nlist = sorted_with_lists(P, dom, dp);
  std::vector<Material> mats(1);
  mats[0].pore = PorePressureConfig{};
  DiagnosticsConfig cfg;
  cfg.gauges = {2.0};
  cfg.gauge_width = 1.0;
  const double sigma = rho * g * H;
  const auto weight_above = [&](std::size_t i) { return rho * g * (H - P.x[i][1]); };
  struct Profile {
    const char* name;
    double a, b;  // sigma' = a + b w
  };
  // the reaches: a section between lattice columns has H x upstream of it (m^2 per metre)
  cfg.reaches = {-1.0, 0.5, 2.02, 10.0};
  {
    const DiagnosticsView d = flow_diagnostics<2>(cfg, P, nlist, mats, Vec<2>(0.0, -g), dp, 0, 0);
    const double expect[] = {0.0, H * 0.5, H * 2.0, H * 4.0};  // 2.02 m: 40 columns of 0.05
    for (std::size_t k = 0; k < cfg.reaches.size(); ++k) {
      const std::string name = gauge_name("volume_behind", cfg.reaches[k]);
      EXPECT_NEAR(column(d, name), expect[k], 1e-12) << name;
    }
  }
  for (const Profile& f : {Profile{"drained", 0.0, 0.47}, Profile{"self-regulated", 300.0, 0.0},
                           Profile{"mixed", 300.0, 0.2}}) {
    for (std::size_t i = 0; i < P.size(); ++i) P.sigma_eff[i] = f.a + f.b * weight_above(i);
    const DiagnosticsView d = flow_diagnostics<2>(cfg, P, nlist, mats, Vec<2>(0.0, -g), dp, 0, 0);
    const double expect = sigma - (f.a + f.b * sigma);
    std::printf("%s: sigma %.2f Pa (rho g H %.2f), pbed %.2f Pa (expected %.2f)\n", f.name, column(d, "sigma_2"),
                sigma, column(d, "pbed_2"), expect);
    EXPECT_NEAR(column(d, "sigma_2"), sigma, 1e-9 * sigma);
    EXPECT_NEAR(column(d, "pbed_2"), expect, 1e-9 * sigma) << f.name;
  }
}

// The front by the flow's thickness (diagnostics.front_depth; front_h_x): a body 0.2 m
// thick (4 rows of dp 0.05 m over x = 0-2 m, 2076 kg/m^3) with a tip of lone particles
// at x = 2.3, 2.8, ..., 4.8 m (one 0.05 x 0.05 m^2 particle every 0.5 m: 5 mm of flow
// over a 1 m window). With a 1 m window and a depth of 1 cm, the window behind x = 2.8
// holds the body's last 4 columns (0.04 m^2 per metre, 4 cm) and the particle at 2.8, the
// one behind 3.3 only two tip particles (0.005 m^2): front_h_x = 2.8 m, by hand. With 5
// cm it is 2.3 m (the window behind it holds 14 body columns, 0.14 m^2); with 30 cm,
// thicker than the body, none (NaN). front_x, which counts flowing neighbours, stops at
// the body's last column, x = 1.975 m, whatever the depth.
TEST(FlowGauges, FrontByThicknessIgnoresAThinTip) {
  const double dp = 0.05, rho = 2076;
  Domain<2> dom;
  dom.lo = Vec<2>(-0.5, -0.5);
  dom.hi = Vec<2>(6.0, 1.0);
  Particles<2> P;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 40; ++c)
      P.push_back(Vec<2>((c + 0.5) * dp, (r + 0.5) * dp), Vec<2>::Zero(), rho, rho * dp * dp, 0, Phase::Fluid);
  for (int k = 0; k < 6; ++k)
    P.push_back(Vec<2>(2.3 + 0.5 * k, 0.5 * dp), Vec<2>::Zero(), rho, rho * dp * dp, 0, Phase::Fluid);
  const NeighbourList<2> nlist = sorted_with_lists(P, dom, dp);
  std::vector<Material> mats(1);
  DiagnosticsConfig cfg;
  cfg.gauge_width = 1.0;
  {
    const DiagnosticsView d = flow_diagnostics<2>(cfg, P, nlist, mats, Vec<2>(0.0, -9.81), dp, 0, 0);
    for (const std::string& name : d.names) EXPECT_NE(name, "front_h_x") << "written with front_depth 0";
  }
  struct Expect {
    double depth, front_h;
  };
  for (const Expect e : {Expect{0.01, 2.8}, Expect{0.05, 2.3}, Expect{0.3, std::nan("")}}) {
    cfg.front_depth = e.depth;
    const DiagnosticsView d = flow_diagnostics<2>(cfg, P, nlist, mats, Vec<2>(0.0, -9.81), dp, 0, 0);
    std::printf("front_depth %.2f m: front_h_x %.4f m (expected %.4f), front_x %.4f m\n", e.depth,
                column(d, "front_h_x"), e.front_h, column(d, "front_x"));
    if (std::isnan(e.front_h))
      EXPECT_TRUE(std::isnan(column(d, "front_h_x"))) << "depth " << e.depth;
    else
      EXPECT_DOUBLE_EQ(column(d, "front_h_x"), e.front_h) << "depth " << e.depth;
    EXPECT_DOUBLE_EQ(column(d, "front_x"), 39.5 * dp);
  }
}

}  // namespace
}  // namespace df
