// Geometry primitives: particle counts, spacing, masses and initial densities, and the
// errors for regions the spacing cannot fill or that overlap.
#include "setup/geometry.hpp"
#include "setup/initial_state.hpp"
#include "shapes/box.hpp"
#include "shapes/channel.hpp"
#include "shapes/polygon.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace df {
namespace {

using test::entry;

PrimitiveConfig box2(Vec3 lo, Vec3 hi) {
  BoxShape b;
  b.min = lo;
  b.max = hi;
  return entry(b);
}

TEST(Geometry, BoxFillsWholeCellsAndKeepsItsVolume) {
  // 0.146 / 0.01 is not whole: 15 cells of 0.146/15, the region is filled exactly
  const auto seeds = generate(box2({0, 0, 0}, {0.146, 0.1, 0}), 2, 0.01);
  ASSERT_EQ(seeds.size(), 15u * 10u);
  double volume = 0;
  for (const auto& s : seeds) volume += s.volume;
  EXPECT_NEAR(volume, 0.146 * 0.1, 1e-12);
  EXPECT_NEAR(seeds.front().x[0], 0.5 * 0.146 / 15, 1e-12);
  EXPECT_NEAR(seeds.front().depth, 0.1 - 0.005, 1e-12);
}

TEST(Geometry, TankWallsHaveTheirLayers) {
  TankShape t;
  t.max = {0.1, 0.05, 0};
  t.layers = 3;
  // 2-D: (10 + 6) x (5 + 3) lattice minus the 10 x 5 interior
  EXPECT_EQ(generate(entry(t), 2, 0.01).size(), 16u * 8u - 50u);
  t.open_top = false;
  EXPECT_EQ(generate(entry(t), 2, 0.01).size(), 16u * 11u - 50u);
  // 3-D open top: (10+6) x (5+6) x (4+3) - 10 x 5 x 4
  TankShape t3 = t;
  t3.open_top = true;
  t3.max = {0.1, 0.05, 0.04};
  EXPECT_EQ(generate(entry(t3), 3, 0.01).size(), 16u * 11u * 7u - 200u);
}

TEST(Geometry, PolygonAndFrame) {
  PolygonShape poly;
  poly.vertices = {{0, 0}, {1, 0}, {0, 1}};  // right triangle, area 1/2
  const auto seeds = generate(entry(poly), 2, 0.01);
  EXPECT_NEAR(static_cast<double>(seeds.size()) * 1e-4, 0.5, 0.01);
  // rotated by 30 degrees: local +x points down the slope
  poly.vertices = {{0, 0}, {0.1, 0}, {0.1, 0.01}, {0, 0.01}};
  PrimitiveConfig p = entry(poly);
  p.frame.angle_deg = 30;
  const auto tilted = generate(p, 2, 0.01);
  ASSERT_EQ(tilted.size(), 10u);
  const auto& last = tilted.back();  // local (0.095, 0.005)
  EXPECT_NEAR(last.x[0], 0.095 * std::cos(M_PI / 6) + 0.005 * std::sin(M_PI / 6), 1e-12);
  EXPECT_NEAR(last.x[1], -0.095 * std::sin(M_PI / 6) + 0.005 * std::cos(M_PI / 6), 1e-12);
  const Vec3 up = frame_up(p.frame, 2);
  EXPECT_NEAR(up[0], 0.5, 1e-12);
  EXPECT_NEAR(up[1], std::cos(M_PI / 6), 1e-12);
  // Placer::local undoes the placement (the set-up's side-wall check works in local axes)
  for (int dim : {2, 3}) {
    const Placer place(Frame{{0.3, -0.2, 1.1}, 30}, dim);
    const Vec3 l = dim == 3 ? Vec3{0.7, 0.4, -0.25} : Vec3{0.7, -0.25, 0};  // 2-D: [x, z]
    const Vec3 back = place.local(place(l));
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(back[a], l[a], 1e-12) << dim << "-D, component " << a;
  }
}

TEST(Geometry, ChannelFloorAndWalls) {
  ChannelShape c;
  c.length = 1.0;
  c.layers = 2;
  EXPECT_EQ(generate(entry(c), 2, 0.1).size(), 20u);  // floor only in 2-D
  c.width = 0.4;
  c.wall_height = 0.3;
  // 3-D: floor 10 x (4 + 4) x 2, side walls 10 x 4 x 3
  EXPECT_EQ(generate(entry(c), 3, 0.1).size(), 160u + 120u);
}

TEST(Geometry, DpLargerThanRegionIsAnError) {
  try {
    generate(box2({0, 0, 0}, {0.01, 1, 0}), 2, 0.05);
    FAIL() << "no error";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("geometry[0]: dp = 0.05 m is larger than the region, which is 0.01 m along x"),
              std::string::npos)
        << e.what();
  }
}

const char* kCase = R"(dimension: 2
dp: 0.01
materials:
  water: {density: 1000, sound_speed: 20}
geometry:
  - tank: {min: [0, 0], max: [0.2, 0.2]}
  - box: {min: [0, 0], max: [0.1, 0.1]}
    kind: fluid
    material: water
time: {end: 0.1, output_interval: 0.01}
)";

TEST(InitialState, HydrostaticDensityAndMass) {
  const CaseConfig cfg = read_case_text(kCase, "c.yaml");
  const InitialState<2> st = build_initial_state<2>(cfg);
  const Tait& eos = st.materials[0].eos;
  EXPECT_DOUBLE_EQ(eos.c0(), 20.0);
  int fluid = 0;
  for (std::size_t i = 0; i < st.particles.size(); ++i) {
    if (st.particles.phase[i] != Phase::Fluid) {
      EXPECT_DOUBLE_EQ(st.particles.rho[i], 1000.0);
      continue;
    }
    ++fluid;
    const double depth = 0.1 - st.particles.x[i][1];
    EXPECT_NEAR(eos.pressure(st.particles.rho[i]), 1000 * 9.81 * depth, 1e-6);
    EXPECT_NEAR(st.particles.mass[i], 1000 * 1e-4, 1e-12);
  }
  EXPECT_EQ(fluid, 100);
}

// The 3-D USGS hopper's debris (1.63 m deep) stood at the top of 1.6 m side walls and
// spilled over them (docs/validation.md, "The gate release in 3-D"): the set-up warns of
// it, naming both entries, and not for the case's 1.9 m walls.
TEST(InitialState, WarnsOfDebrisAtTheTopOfTheSideWalls) {
  const auto warnings = [](const std::string& height) {
    std::vector<std::string> overrides{"dimension=3", "dp=0.2"};
    if (!height.empty()) overrides.push_back("geometry.0.flume.wall_height=" + height);
    std::vector<std::string> out;
    for (const auto& note :
         build_initial_state<3>(test::load_case(test::source_path("cases/usgs_gate_release.yaml"), overrides)).notes)
      if (note.rfind("warning:", 0) == 0) out.push_back(note);
    return out;
  };
  EXPECT_TRUE(warnings("").empty());
  const auto low = warnings("1.6");  // the hopper's top particles' tops at 1.6 m (dp 0.2)
  ASSERT_EQ(low.size(), 1u);
  EXPECT_NE(low[0].find("particles of "), std::string::npos) << low[0];
  EXPECT_NE(low[0].find("geometry[3]"), std::string::npos) << low[0];  // the debris
  EXPECT_NE(low[0].find("side walls of "), std::string::npos) << low[0];
  EXPECT_NE(low[0].find("geometry[0]"), std::string::npos) << low[0];  // the flume
  EXPECT_TRUE(warnings("1.4").size() == 1u && warnings("1.7").empty());
}

TEST(InitialState, OverlappingRegionsAreAnError) {
  std::string text = kCase;
  text += "";
  const std::string extra = "  - box: {min: [0.05, 0.05], max: [0.15, 0.15]}\n    kind: fluid\n    material: water\n";
  text.insert(text.find("time:"), extra);
  const CaseConfig cfg = read_case_text(text, "c.yaml");
  try {
    build_initial_state<2>(cfg);
    FAIL() << "no error";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("c.yaml:7: geometry[1]: overlaps geometry[2] (line 10)"), std::string::npos)
        << e.what();
  }
}

TEST(InitialState, ParticlesOutsideTheDomainAreAnError) {
  std::string text = kCase;
  text.insert(text.find("materials:"), "domain: {min: [0, 0], max: [0.5, 0.5]}\n");
  const CaseConfig cfg = read_case_text(text, "c.yaml");
  try {
    build_initial_state<2>(cfg);
    FAIL() << "no error";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("c.yaml:7: geometry[0]: places particles outside the domain"),
              std::string::npos)
        << e.what();
  }
}

// perturbation: each coordinate of a moving particle moved by less than a dp, walls not
// at all; the same seed gives the same positions, another seed others.
TEST(InitialState, PerturbationMovesTheMovingParticlesOnlyAndFollowsTheSeed) {
  const CaseConfig plain = read_case_text(kCase, "c.yaml");
  const auto with = [](const std::string& seed) {
    return build_initial_state<2>(
        read_case_text(kCase, "c.yaml", {"perturbation.amplitude=0.01", "perturbation.seed=" + seed}));
  };
  const InitialState<2> ref = build_initial_state<2>(plain);
  const InitialState<2> a = with("7"), b = with("7"), c = with("8");
  ASSERT_EQ(a.particles.size(), ref.particles.size());
  double largest = 0, moved_walls = 0, differ = 0;
  for (std::size_t i = 0; i < ref.particles.size(); ++i) {
    const Vec<2> d = a.particles.x[i] - ref.particles.x[i];
    if (ref.particles.phase[i] == Phase::Boundary) {
      moved_walls = std::max(moved_walls, d.cwiseAbs().maxCoeff());
      continue;
    }
    largest = std::max(largest, d.cwiseAbs().maxCoeff());
    EXPECT_EQ(a.particles.x[i], b.particles.x[i]);
    differ = std::max(differ, (a.particles.x[i] - c.particles.x[i]).cwiseAbs().maxCoeff());
  }
  EXPECT_EQ(moved_walls, 0.0);
  EXPECT_LE(largest, 0.01 * 0.01);       // amplitude times dp
  EXPECT_GT(largest, 0.9 * 0.01 * 0.01);  // 200 uniform draws reach near the bound
  EXPECT_GT(differ, 0.0);
}

TEST(InitialState, PerturbationAmplitudeOutOfRangeIsAnError) {
  try {
    read_case_text(kCase, "c.yaml", {"perturbation.amplitude=0.5", "perturbation.seed=1"});
    FAIL() << "no error";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("perturbation.amplitude"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace df
