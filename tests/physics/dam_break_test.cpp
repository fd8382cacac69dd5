// 2-D dam break (cases/dam_break_2d.yaml) against the surge front measured by
// Koshizuka & Oka (1996), tests/data/koshizuka_oka_1996_front.csv.
//
// Tolerance: the computed front must not lag the measured one by more than 5 % and
// may lead it by at most 20 % of Z, at every measured time before the surge reaches
// the far wall (Z < 4, T <= 2.4). Why not tighter: the front is converged in dp
// (Z at T = 2.32: 2.97, 3.05, 3.08 at dp = L/20, L/40, L/80), and what remains is the
// known lead of numerical fronts over these experiments, which release the column by
// lifting a gate and run over a real bed; Martin & Moyce's (1952) and Koshizuka &
// Oka's data agree with each other within 5 %. docs/validation.md has the figures.
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace df {
namespace {

struct Point {
  double T, Z;
};

std::vector<Point> read_ko_data() {
  std::ifstream in(test::data_path("koshizuka_oka_1996_front.csv"));
  std::vector<Point> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("dataset", 0) == 0) continue;
    std::stringstream s(line);
    std::string set, t, z;
    std::getline(s, set, ',');
    std::getline(s, t, ',');
    std::getline(s, z, ',');
    if (set == "ko1996") out.push_back({std::stod(t), std::stod(z)});
  }
  return out;
}

void surge_front_against_koshizuka_oka(const std::vector<std::string>& overrides) {
  const std::vector<Point> data = read_ko_data();
  ASSERT_EQ(data.size(), 9u);
  const double L = 0.146, g = 9.81, T_max = 2.4;
  const double t_scale = std::sqrt(2 * g / L);  // T = t sqrt(2 g / L)
  CaseConfig cfg = test::load_case(test::source_path("cases/dam_break_2d.yaml"), overrides);
  Simulation<2> sim(cfg);

  std::vector<double> ts, zs;  // Z(T) of the computed front, every step
  test::run_until(sim, T_max / t_scale, [&](Simulation<2>& s) {
    if (s.step_count() % 20) return;
    const DiagnosticsView d = s.view().diagnostics;
    for (std::size_t k = 0; k < d.names.size(); ++k)
      if (d.names[k] == "front_x") {
        ts.push_back(s.time() * t_scale);
        zs.push_back((d.values[k] + 0.5 * cfg.dp) / L);  // the particle's edge
      }
  });
  int compared = 0;
  for (const Point& p : data) {
    if (p.T == 0 || p.T > T_max) continue;
    std::size_t k = 1;
    while (k + 1 < ts.size() && ts[k] < p.T) ++k;
    const double w = (p.T - ts[k - 1]) / (ts[k] - ts[k - 1]);
    const double Z = zs[k - 1] * (1 - w) + zs[k] * w;
    const double rel = (Z - p.Z) / p.Z;
    std::printf("T = %.3f  Z measured %.3f  computed %.3f  (%+.1f %%)\n", p.T, p.Z, Z, 100 * rel);
    EXPECT_GT(rel, -0.05) << "T = " << p.T;
    EXPECT_LT(rel, 0.20) << "T = " << p.T;
    ++compared;
  }
  EXPECT_EQ(compared, 6);
}

TEST(DamBreak, SurgeFrontAgainstKoshizukaOka) { surge_front_against_koshizuka_oka({}); }  // the case's Verlet

// the leapfrog (one evaluation and a density-rate pass a step), the same tolerances
TEST(DamBreak, SurgeFrontAgainstKoshizukaOkaLeapfrog) {
  surge_front_against_koshizuka_oka({"numerics.integrator=leapfrog"});
}

// the plain walk on half cells (another sort order, so another round-off), the same tolerances
TEST(DamBreak, SurgeFrontAgainstKoshizukaOkaPlainWalk) {
  surge_front_against_koshizuka_oka({"numerics.neighbour_search=walk"});
}

}  // namespace
}  // namespace df
