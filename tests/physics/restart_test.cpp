// Restart equivalence: N steps straight through, or N/2 steps, a checkpoint file, a
// fresh solver restored from it and N/2 more, give bitwise the same particles. And a
// damaged, truncated or foreign-version checkpoint is refused with its reason.
#include "checkpoint/checkpoint_file.hpp"
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

namespace df {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("debrisflow_restart_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void expect_same_state(const SolverState& a, const SolverState& b) {
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(std::memcmp(&a.time, &b.time, sizeof a.time), 0);
  ASSERT_EQ(a.arrays.size(), b.arrays.size());
  for (std::size_t k = 0; k < a.arrays.size(); ++k) {
    EXPECT_EQ(a.arrays[k].name, b.arrays[k].name);
    EXPECT_TRUE(a.arrays[k].bytes == b.arrays[k].bytes) << a.arrays[k].name << " differs after the restart";
  }
}

void restart_matches(const std::string& case_file, const std::vector<std::string>& overrides, int steps) {
  const CaseConfig cfg = test::load_case(test::source_path(case_file), overrides);
  const checkpoint::CaseSource source{"case text", overrides};
  auto straight = make_solver(cfg);
  for (int k = 0; k < steps; ++k) straight->step();

  auto first = make_solver(cfg);
  for (int k = 0; k < steps / 2; ++k) first->step();
  const fs::path file = scratch(cfg.name) / checkpoint::file_name(first->step_count());
  checkpoint::write(file, first->save_state(), source);
  first.reset();

  const checkpoint::Checkpoint c = checkpoint::read(file);
  EXPECT_EQ(c.source.overrides, overrides);
  auto resumed = make_solver(cfg);
  resumed->restore_state(c.state);
  while (resumed->step_count() < static_cast<std::uint64_t>(steps)) resumed->step();
  expect_same_state(straight->save_state(), resumed->save_state());
}

TEST(Restart, BitwiseEquivalentVerletDamBreak) { restart_matches("cases/dam_break_2d.yaml", {"dp=0.0073"}, 1200); }

TEST(Restart, BitwiseEquivalentCoulombBedAndEvolvingPorePressure) {
  // the gate release's first steps: gates, Coulomb walls, sigma', m and chi carried over
  restart_matches("cases/usgs_gate_release.yaml",
                  {"walls.slip=coulomb", "walls.friction_angle=40.7", "materials.debris.yield.pore_pressure_ratio=0",
                   "materials.debris.pore_pressure.column=0.5", "materials.debris.pore_pressure.segregation=profile",
                   "materials.debris.pore_pressure.sorting_length=0.01"},
                  400);
}
TEST(Restart, BitwiseEquivalentErosionByStress) {
  // the checkpoint (step 300, t = 0.02 s) falls while the bed's top is overloaded but has
  // not yet failed: the overload clocks are carried over, and the failure comes after
  restart_matches("cases/bed_failure_depth_2d.yaml", {"materials.debris.mu_max=1000", "phase_change.failure_time=0.02"},
                  600);
}
TEST(Restart, BitwiseEquivalentErosionAtARate) {
  // the rate criterion: the checkpoint (step 1500, t = 0.0099 s) falls after the surface
  // has eroded the top layer (at t = 0.008 s, failure_time 0.005 s) and stopped inside the
  // next: each column's eroded surface is carried over (one restarted from the bed's top
  // differs in the final state)
  restart_matches("cases/bed_failure_depth_2d.yaml", {"phase_change.criterion=rate", "phase_change.failure_time=0.005"},
                  3000);
}
TEST(Restart, BitwiseEquivalentViscoplasticWetBed) {
  // symplectic steps, rheology, softening and the phase change (its rest clocks too)
  restart_matches("cases/bed_strip_entrainment_2d.yaml", {"materials.bed.sediment.saturation=1"}, 3000);
}

TEST(Restart, BitwiseEquivalentAcrossAGateRelease) {
  // the symplectic scheme with the rheology pass (the entrainment cases' numerics; the
  // gate release's until 2026-12-24); stops at 0.7 s, the doors half open
  restart_matches("cases/usgs_gate_release.yaml",
                  {"dp=0.2", "numerics.integrator=symplectic", "numerics.rheology_update=current"}, 3000);
}

TEST(Restart, BitwiseEquivalentLeapfrog) {
  // the case's own numerics (leapfrog, lagged rheology): the checkpoint holds the
  // half-step velocities the leapfrog carries and the lagged mu_eff and lambda
  restart_matches("cases/usgs_gate_release.yaml", {"dp=0.2"}, 3000);
}

TEST(Restart, BitwiseEquivalentLaggedRheology) {
  // the lagged rheology with the symplectic scheme: the lagged mu_eff and lambda the next
  // force pass takes, between two evaluations a step
  restart_matches("cases/usgs_gate_release.yaml",
                  {"dp=0.2", "numerics.integrator=symplectic", "numerics.rheology_update=lagged"}, 3000);
}

TEST(Restart, BitwiseEquivalentWithTheCellWalk) {
  // no lists: the masks are rebuilt from the checkpoint's build positions
  restart_matches("cases/usgs_gate_release.yaml", {"dp=0.2", "numerics.neighbour_search=cells"}, 3000);
}

TEST(Restart, BitwiseEquivalentWithSmoothSideWalls) {
  // 3-D, the side walls' smooth flags a state array the restart carries
  const std::string file = "tests/cases/coulomb_slide_channel_3d.yaml";
  auto sim = make_solver(test::load_case(test::source_path(file)));
  const SolverState state = sim->save_state();
  std::size_t smooth = 0;
  for (const auto& a : state.arrays)
    if (a.name == "smooth_wall")
      for (char b : a.bytes) smooth += b != 0;
  EXPECT_GT(smooth, 0u);
  restart_matches(file, {}, 400);
}

TEST(Restart, BitwiseEquivalentWithThePlainWalk) {
  // no lists, no masks: the walk's cells and wall flags are rebuilt from the build positions
  restart_matches("cases/usgs_gate_release.yaml", {"dp=0.2", "numerics.neighbour_search=walk"}, 3000);
}

// A run keeps only the state fields it uses: a dam break no gate times, phase-change
// clocks or pore pressure; the gate release its gates and pore pressure. A checkpoint of
// the older layout, which held every field, restores into the same run, the unused
// fields dropped; one whose kept field has the wrong length is refused.
TEST(Restart, OnlyTheStateFieldsARunUses) {
  Simulation<2> dam(test::load_case(test::source_path("cases/dam_break_2d.yaml"), {"dp=0.0146"}));
  const Particles<2>& P = dam.particles();
  EXPECT_TRUE(P.release_time.empty() && P.at_rest.empty() && P.sigma_eff.empty() && P.solid_frac.empty() &&
              P.coarse.empty());
  // no bed: no initial positions or displacements; Newtonian: none of the rheology's fields
  EXPECT_TRUE(P.x0.empty() && P.disp.empty());
  EXPECT_TRUE(P.shear_rate.empty() && P.mu_eff.empty() && P.tau_y.empty() && P.lambda.empty() && P.yielded.empty());
  Simulation<2> gate(test::load_case(test::source_path("cases/usgs_gate_release.yaml"), {"dp=0.2"}));
  const Particles<2>& G = gate.particles();
  EXPECT_EQ(G.release_time.size(), G.size());
  EXPECT_EQ(G.sigma_eff.size(), G.size());
  EXPECT_EQ(G.coarse.size(), G.size());
  EXPECT_EQ(G.mu_eff.size(), G.size());  // viscoplastic debris
  EXPECT_EQ(G.lambda.size(), G.size());
  EXPECT_TRUE(G.x0.empty() && G.disp.empty());  // a rigid bed
  Simulation<2> strip(test::load_case(test::source_path("cases/bed_strip_entrainment_2d.yaml")));
  EXPECT_EQ(strip.particles().x0.size(), strip.particles().size());  // a bed, whose erosion they measure
  EXPECT_EQ(strip.particles().disp.size(), strip.particles().size());

  for (int k = 0; k < 50; ++k) dam.step();
  SolverState older = dam.save_state();
  const std::size_t n = P.size();
  for (auto& a : older.arrays)
    if (a.name == "release_time" || a.name == "at_rest" || a.name == "sigma_eff" || a.name == "displacement") {
      ASSERT_EQ(a.count, 0u) << a.name;
      a.count = n;
      a.bytes.assign(n * (a.name == "displacement" ? sizeof(Vec<2>) : sizeof(Real)), 0);
    }
  Simulation<2> resumed(test::load_case(test::source_path("cases/dam_break_2d.yaml"), {"dp=0.0146"}));
  resumed.restore_state(older);
  EXPECT_TRUE(resumed.particles().release_time.empty() && resumed.particles().sigma_eff.empty() &&
              resumed.particles().disp.empty());
  for (int k = 0; k < 50; ++k) {
    dam.step();
    resumed.step();
  }
  expect_same_state(dam.save_state(), resumed.save_state());

  SolverState broken = gate.save_state();
  for (auto& a : broken.arrays)
    if (a.name == "sigma_eff") {
      a.count = 3;
      a.bytes.resize(3 * sizeof(Real));
    }
  Simulation<2> refused(test::load_case(test::source_path("cases/usgs_gate_release.yaml"), {"dp=0.2"}));
  try {
    refused.restore_state(broken);
    ADD_FAILURE() << "a sigma_eff of 3 entries was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("array sigma_eff has 3 entries for"), std::string::npos) << e.what();
  }
}

class DamagedCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    const CaseConfig cfg = test::load_case(test::source_path("cases/dam_break_2d.yaml"), {"dp=0.0146"});
    auto s = make_solver(cfg);
    for (int k = 0; k < 10; ++k) s->step();
    file = scratch("damaged") / "checkpoint_000000010.dfc";
    checkpoint::write(file, s->save_state(), {"text", {}});
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  void rewrite() const {
    std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  std::string refusal() const {
    try {
      checkpoint::read(file);
    } catch (const checkpoint::CheckpointError& e) {
      return e.what();
    }
    return "";
  }
  fs::path file;
  std::vector<char> bytes;
};

TEST_F(DamagedCheckpoint, SoundOneReads) { EXPECT_EQ(refusal(), ""); }

TEST_F(DamagedCheckpoint, TruncatedIsRefused) {
  bytes.resize(bytes.size() - 100);
  rewrite();
  EXPECT_NE(refusal().find("truncated"), std::string::npos) << refusal();
}

TEST_F(DamagedCheckpoint, FlippedByteIsRefused) {
  bytes[bytes.size() / 2] ^= 0x10;
  rewrite();
  EXPECT_NE(refusal().find("checksum mismatch"), std::string::npos) << refusal();
}

TEST_F(DamagedCheckpoint, OtherFormatVersionIsRefused) {
  bytes[8] = 99;  // the u32 version follows the 8-byte magic
  rewrite();
  EXPECT_NE(refusal().find("format version 99"), std::string::npos) << refusal();
}

TEST_F(DamagedCheckpoint, OtherFileIsRefused) {
  std::ofstream(file) << "not a checkpoint at all, just some text of a reasonable length here";
  EXPECT_NE(refusal().find("not a debrisflow checkpoint"), std::string::npos) << refusal();
}

}  // namespace
}  // namespace df
