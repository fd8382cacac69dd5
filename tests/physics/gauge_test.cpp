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
#include "sim_support.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace df
