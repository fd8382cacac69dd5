// numerics.rheology_update: lagged. The force pass gathers the velocity gradient on its own
// pairs (physics/force_pass.hpp) and the laws follow it (rheology_laws_pass): on a flow in
// motion, the shear rates, viscosities, yield stresses, lambdas and yield flags are bit for
// bit those of the rheology pass (physics/rheology_pass.hpp) at the same state, with
// no-slip walls and a static bed (the bed strip) and with Coulomb walls (the gate release).
// A lagged run restarts bitwise, gives the same result at 1 and 2 threads, and refuses a
// checkpoint without its lagged fields.
#include "core/parallel.hpp"
#include "physics/force_pass.hpp"
#include "physics/rheology_pass.hpp"
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

namespace df {
namespace {

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Runs the case `steps` steps (rheology_update: current), then computes the rheology of
// the same state both ways and compares every non-boundary particle's fields.
void gathered_gradient_matches(const std::string& case_file, const std::vector<std::string>& overrides, int steps) {
  const CaseConfig cfg = test::load_case(test::source_path(case_file), overrides);
  Simulation<2> sim(cfg);
  for (int k = 0; k < steps; ++k) sim.step();
  const Real ratio = cfg.phase_change.yield_stress_ratio;
  const BasalFriction friction(cfg.walls, sim.kernel(), cfg.dp, to_vec<2>(cfg.gravity).norm());

  Particles<2> A = sim.particles();  // the rheology pass
  rheology_pass(A, sim.neighbours(), sim.kernel(), sim.materials(), ratio, friction.on);

  Particles<2> B = sim.particles();  // the force pass's gradient, then the laws alone
  B.mu_lag.assign(B.size(), 0.0);
  B.lambda_lag.assign(B.size(), 0.0);
  std::vector<std::uint16_t> debris(B.size(), 0);
  const Real h = sim.kernel().h();
  ForceSettings<2> set{&cfg.numerics, true, 0.01 * h * h, friction};
  set.debris_neighbours = &debris;
  force_pass(B, sim.neighbours(), sim.kernel(), sim.materials(), set, to_vec<2>(cfg.gravity), sim.domain());
  rheology_laws_pass(B, sim.materials(), ratio, debris);

  std::size_t compared = 0, sheared = 0, static_sheared = 0, yielded = 0, differ = 0;
  for (std::size_t i = 0; i < A.size(); ++i) {
    if (A.phase[i] == Phase::Boundary) continue;
    ++compared;
    sheared += A.shear_rate[i] > 0;
    static_sheared += A.phase[i] == Phase::SedimentStatic && A.shear_rate[i] > 0;
    yielded += A.yielded[i];
    const bool same = same_bits(A.shear_rate[i], B.shear_rate[i]) && same_bits(A.mu_eff[i], B.mu_eff[i]) &&
                      same_bits(A.tau_y[i], B.tau_y[i]) && same_bits(A.lambda[i], B.lambda[i]) &&
                      A.yielded[i] == B.yielded[i] && same_bits(B.mu_lag[i], B.mu_eff[i]) &&
                      same_bits(B.lambda_lag[i], B.lambda[i]);
    if (!same && differ++ < 5)
      ADD_FAILURE() << "particle " << i << ": shear rate " << A.shear_rate[i] << " / " << B.shear_rate[i]
                    << ", mu_eff " << A.mu_eff[i] << " / " << B.mu_eff[i];
  }
  EXPECT_EQ(differ, 0u) << "of " << compared;
  // a flow in motion: most particles sheared, some yielded
  EXPECT_GT(sheared, compared / 2) << "of " << compared;
  EXPECT_GT(yielded, 0u);
  if (case_file.find("bed_strip") != std::string::npos) {
    EXPECT_GT(static_sheared, 0u) << "a static bed, sheared";
  }
}

TEST(LaggedRheology, ForcePassGradientIsTheRheologyPassOnesNoSlipWallsAndStaticBed) {
  // HBP debris over a wet bed on a 31 degree slope, no-slip walls, the phase change
  gathered_gradient_matches("cases/bed_strip_entrainment_2d.yaml", {"materials.bed.sediment.saturation=1"}, 600);
}

TEST(LaggedRheology, ForcePassGradientIsTheRheologyPassOnesCoulombWalls) {
  // the gate release at dp 0.2, the doors open (t = 0.9 s): free-slip Coulomb walls, pore pressure
  gathered_gradient_matches("cases/usgs_gate_release.yaml",
                            {"dp=0.2", "numerics.integrator=symplectic", "numerics.rheology_update=current"}, 2500);
}

TEST(LaggedRheology, SameAtOneAndTwoThreadsAndItsFieldsCarried) {
  const CaseConfig cfg = test::load_case(test::source_path("cases/bed_strip_entrainment_2d.yaml"),
                                         {"materials.bed.sediment.saturation=1", "numerics.rheology_update=lagged"});
  const Particles<2> one = test::run_with_threads<2>(cfg, 1, 800), two = test::run_with_threads<2>(cfg, 2, 800);
  ASSERT_EQ(one.mu_lag.size(), one.size());
  int fields = 0;
  one.visit_state([&](const char* name, const auto& field) {
    two.visit_state([&](const char* other, const auto& f2) {
      if constexpr (std::is_same_v<std::decay_t<decltype(field)>, std::decay_t<decltype(f2)>>)
        if (std::string(name) == other) {
          ++fields;
          EXPECT_TRUE(field.size() == f2.size() &&
                      std::memcmp(field.data(), f2.data(), field.size() * sizeof(field[0])) == 0)
              << name;
        }
    });
  });
  EXPECT_GT(fields, 10);
  // the lagged viscosity is the last evaluation's: what the run's fields hold at the end
  EXPECT_EQ(std::memcmp(one.mu_lag.data(), one.mu_eff.data(), one.size() * sizeof(Real)), 0);
}

TEST(LaggedRheology, RefusesACheckpointWithoutItsFields) {
  const CaseConfig current =
      test::load_case(test::source_path("cases/usgs_gate_release.yaml"), {"dp=0.2", "numerics.rheology_update=current"});
  Simulation<2> sim(current);
  for (int k = 0; k < 10; ++k) sim.step();
  const SolverState s = sim.save_state();
  Simulation<2> lagged(
      test::load_case(test::source_path("cases/usgs_gate_release.yaml"), {"dp=0.2", "numerics.rheology_update=lagged"}));
  // the current run's checkpoint holds the arrays empty; an older one does not hold them at all
  for (const bool older : {false, true}) {
    SolverState t = s;
    if (older)
      std::erase_if(t.arrays, [](const RawArray& a) { return a.name == "lagged_mu_eff" || a.name == "lagged_lambda"; });
    try {
      lagged.restore_state(t);
      ADD_FAILURE() << "a checkpoint without the lagged fields was accepted (older: " << older << ")";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("lagged_mu_eff"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace df
