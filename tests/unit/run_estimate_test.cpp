// The run estimate: particle counts from the geometry without generating it, against the
// particles generate() makes, for every shape of every shipped case (2-D and 3-D), and
// a mistaken dp estimated at once. The memory figure itself is checked against the
// measured peak of whole runs in tests/cli (memory_estimate.cmake).
#include "setup/run_estimate.hpp"
#include "app_settings.hpp"
#include "config/case_reader.hpp"
#include "setup/geometry.hpp"
#include "shapes/box.hpp"
#include "shapes/channel.hpp"
#include "shapes/polygon.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace df {
namespace {

struct CaseRun {
  std::string file;
  std::vector<std::string> overrides;
};

std::vector<CaseRun> shipped_cases() {
  std::vector<CaseRun> runs;
  for (const char* dir : {"cases", "bench/cases"})
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(DEBRISFLOW_SOURCE_DIR) / dir))
      if (e.path().extension() == ".yaml") runs.push_back({e.path().string(), {}});
  // the flume's case files serve both dimensions
  for (const char* f : {"cases/usgs_gate_release.yaml", "cases/usgs_entrainment_wet.yaml"})
    runs.push_back({std::string(DEBRISFLOW_SOURCE_DIR) + "/" + f, {"dimension=3"}});
  return runs;
}

TEST(RunEstimate, CountsEveryShapeOfEveryShippedCaseExactly) {
  std::map<std::string, int> shapes_seen;
  for (const CaseRun& r : shipped_cases()) {
    // the shipped cases have the application's sections too (in situ, output)
    const CaseConfig cfg = app::read_run_case_file(r.file, r.overrides).cfg;
    double boundary = 0, fluid = 0, sediment = 0;
    for (const auto& p : cfg.geometry) {
      const double made = static_cast<double>(generate(p, cfg.dimension, cfg.dp).size());
      EXPECT_EQ(count_seeds(p, cfg.dimension, cfg.dp), made) << r.file << " " << p.where;
      (p.kind == ParticleKind::Boundary ? boundary : p.kind == ParticleKind::Fluid ? fluid : sediment) += made;
      ++shapes_seen[p.shape_key];
    }
    const RunEstimate e = estimate_run(cfg);
    EXPECT_EQ(e.boundary, boundary) << r.file;
    EXPECT_EQ(e.fluid, fluid) << r.file;
    EXPECT_EQ(e.sediment, sediment) << r.file;
  }
  // every shape but the channel (no shipped case has one; ChannelsWithAndWithoutEndWalls)
  for (const char* key : {"box", "tank", "polygon", "wall", "flume"})
    EXPECT_GT(shapes_seen[key], 0) << "no shipped case has a " << key;
}

using test::entry;

TEST(RunEstimate, ChannelsWithAndWithoutEndWalls) {
  ChannelShape c;
  c.length = 0.5;
  c.width = 0.1;
  c.layers = 3;
  for (int dim : {2, 3})
    for (bool ends : {false, true})
      for (Real height : {0.0, 0.08}) {
        c.end_wall_upstream = ends;
        c.end_wall_downstream = !ends;
        c.wall_height = height;
        const PrimitiveConfig p = entry(c);
        EXPECT_EQ(count_seeds(p, dim, 0.01), static_cast<double>(generate(p, dim, 0.01).size()))
            << dim << "-D, ends " << ends << ", wall height " << height;
      }
}

TEST(RunEstimate, ClosedTankAndPolygonIn3D) {
  TankShape t;
  t.min = {0, 0, 0};
  t.max = {0.1, 0.07, 0.05};
  t.layers = 2;
  t.open_top = false;
  const PrimitiveConfig tank = entry(t);
  EXPECT_EQ(count_seeds(tank, 3, 0.01), static_cast<double>(generate(tank, 3, 0.01).size()));
  PolygonShape g;
  g.vertices = {{0, 0}, {0.3, 0}, {0.3, 0.05}, {0.1, 0.2}};
  g.width_min = -0.05;
  g.width_max = 0.05;
  const PrimitiveConfig poly = entry(g);
  EXPECT_EQ(count_seeds(poly, 3, 0.01), static_cast<double>(generate(poly, 3, 0.01).size()));
  // beyond 4 million lattice points (3000 x 2000 at 1e-4 m) the polygon is counted by
  // its area, 0.035 m^2 (shoelace: (0.015 + 0.055) / 2)
  EXPECT_NEAR(count_seeds(poly, 2, 1e-4), 0.035 / 1e-8, 1.0);
}

TEST(RunEstimate, MistakenSpacingIsEstimatedAtOnce) {
  const auto t0 = std::chrono::steady_clock::now();
  const CaseConfig cfg = read_case_file(std::string(DEBRISFLOW_SOURCE_DIR) + "/cases/dam_break_2d.yaml", {"dp=1e-9"});
  const RunEstimate e = estimate_run(cfg);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // the water column, 0.146 x 0.292 m, at 1e-9 m
  EXPECT_NEAR(e.fluid, 0.146e9 * 0.292e9, 1e-6 * e.fluid);
  EXPECT_GT(e.peak_bytes(), 1e18);
  EXPECT_LT(seconds, 0.5);
}

TEST(RunEstimate, NeighboursAreTheLatticePointsWithinSupportAndSkin) {
  CaseConfig cfg = read_case_file(std::string(DEBRISFLOW_SOURCE_DIR) + "/cases/dam_break_2d.yaml");
  // 2-D, coefh 1: h = sqrt(2) dp; support + skin = 2 h (1 + 0.15) = 3.253 dp. Lattice
  // points with i^2 + j^2 < 10.58, by columns i = 0, +-1, +-2, +-3: 7 + 2*7 + 2*5 + 2*3
  // = 37, less the particle itself
  EXPECT_EQ(estimate_run(cfg).neighbours, 36);
  // 3-D: 2 sqrt(3) 1.15 = 3.984 dp, i^2 + j^2 + k^2 < 15.87; by layers k = 0, +-1, +-2,
  // +-3 (each counted by columns as above): 45 + 2*45 + 2*37 + 2*21 = 251, less itself
  cfg = read_case_file(std::string(DEBRISFLOW_SOURCE_DIR) + "/cases/dam_break_3d.yaml");
  EXPECT_EQ(estimate_run(cfg).neighbours, 250);
}

}  // namespace
}  // namespace df
