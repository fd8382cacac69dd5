// The force pass (its neighbours in batches, the pair arithmetic in vectorised loops:
// physics/force_pairs.hpp) against a loop that takes one pair at a time, written here
// from physics/pair_terms.hpp: drho/dt, the acceleration and the viscous signal of every
// particle, bit for bit, on flows in motion: two fluids of different viscosity and sound
// speed (laminar and Monaghan's terms, the multi-material paths), the dam break (one
// material, Fourtakas' diffusion) and a viscoplastic bed strip (Morris' term, walls'
// no-slip velocity); and the leapfrog's density-rate pass against the force pass's drho/dt.
#include "physics/force_pass.hpp"
#include "setup/initial_state.hpp"
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

namespace df {
namespace {

template <int D>
struct Rates {
  std::vector<Real> drho, signal;
  std::vector<Vec<D>> acc;
};

// One pair at a time (no Coulomb walls, no stress tensor: the cases below have none).
template <int D>
Rates<D> reference(const Particles<D>& P, const NeighbourList<D>& nlist, const WendlandC2<D>& kernel,
                   const std::vector<Material>& materials, const NumericsConfig& num, bool viscoplastic,
                   const Vec<D>& g) {
  const Real h = kernel.h(), eta2 = 0.01 * h * h, eta2_visc = 1e-2 * eta2;
  const bool morris = viscoplastic, laminar = !viscoplastic && num.viscosity == ViscosityModel::Laminar;
  const DiffusionModel diff = num.delta > 0 ? num.diffusion : DiffusionModel::None;
  Rates<D> out{std::vector<Real>(P.size(), 0.0), std::vector<Real>(P.size(), 0.0),
               std::vector<Vec<D>>(P.size(), Vec<D>::Zero())};
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Phase ph_i = P.phase[i];
    const bool mobile_i = moves(ph_i);
    if (!P.active[i] || (num.boundary == BoundaryModel::Extrapolated && ph_i == Phase::Boundary)) continue;
    const Material& mi = materials[P.material[i]];
    const Real c_i = mi.eos.c0(), rho_i = P.rho[i], p_i = P.p[i];
    const Real mu_i = morris ? P.mu_eff[i] : 0.0;
    const bool diffuses = diff != DiffusionModel::None && ph_i != Phase::Boundary;
    Real drho = 0, signal = 0;
    Vec<D> acc = Vec<D>::Zero();
    nlist.for_each_neighbour(i, P.x, [&](std::size_t j, const Vec<D>& r, Real r2) {
      const bool mobile_j = moves(P.phase[j]);
      if (!mobile_i && !mobile_j) return;
      const Real F = kernel.gradient_factor(std::sqrt(r2));
      const Vec<D> grad = F * r;
      const Vec<D> v = P.v[i] - P.v[j];
      const Real V_j = P.mass[j] * P.inv_rho[j];
      drho += terms::continuity<D>(rho_i, V_j, v, grad);
      if (diffuses && P.phase[j] != Phase::Boundary && P.material[j] == P.material[i]) {
        Real drho_ji = P.rho[j] - rho_i;
        if (diff == DiffusionModel::Fourtakas) drho_ji -= mi.eos.rho0() / (c_i * c_i) * g.dot(-r);
        drho += terms::diffusion(num.delta * h * c_i, drho_ji, F, r2, eta2, V_j);
      }
      if (!mobile_i) return;
      const Real mu = terms::mu_ij<D>(h, v, r, r2, eta2);
      signal = std::max(signal, std::abs(mu));
      acc += terms::pressure<D>(P.mass[j], p_i, P.p[j], P.inv_rho[i], P.inv_rho[j], grad);
      const auto v_visc = [&] { return mobile_j ? v : Vec<D>(P.v[i] - P.v_wall[j]); };  // a wall's no-slip
      if (morris) {
        const Real mu_sum = mobile_j ? mu_i + P.mu_eff[j] : 2.0 * mu_i;
        acc += terms::morris_viscosity<D>(P.mass[j], mu_sum, P.inv_rho[i], P.inv_rho[j], F, r2, eta2_visc, v_visc());
      } else if (laminar) {
        const Real nu = 0.5 * (mi.nu + materials[P.material[j]].nu);
        const Real nu_ij = mi.nu == materials[P.material[j]].nu ? mi.nu : nu;
        acc += terms::laminar_viscosity<D>(P.mass[j], nu_ij, rho_i, P.rho[j], F, r2, eta2_visc, v_visc());
      }
      if (num.alpha > 0) {
        const Real c_j = materials[P.material[j]].eos.c0();
        const Real c_bar = c_j == c_i ? c_i : 0.5 * (c_i + c_j);
        acc += terms::artificial_viscosity<D>(P.mass[j], num.alpha, c_bar, 0.5 * (rho_i + P.rho[j]), mu, grad);
      }
    });
    out.drho[i] = drho;
    out.acc[i] = mobile_i ? Vec<D>(acc + g) : Vec<D>::Zero();
    out.signal[i] = signal;
  }
  return out;
}

template <int D>
void expect_pass_matches_reference(const CaseConfig& cfg, int steps) {
  Simulation<D> sim(cfg);
  for (int k = 0; k < steps; ++k) sim.step();
  Particles<D> P = sim.particles();
  bool viscoplastic = false;
  for (const auto& m : sim.materials()) viscoplastic = viscoplastic || m.viscoplastic();
  ForceSettings<D> set;
  set.numerics = &cfg.numerics;
  set.viscoplastic = viscoplastic;
  set.eta2 = 0.01 * sim.kernel().h() * sim.kernel().h();
  const Vec<D> g = to_vec<D>(cfg.gravity);
  force_pass(P, sim.neighbours(), sim.kernel(), sim.materials(), set, g, sim.domain());
  const Rates<D> ref = reference(P, sim.neighbours(), sim.kernel(), sim.materials(), cfg.numerics, viscoplastic, g);
  std::size_t moving = 0, differ = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    moving += moves(P.phase[i]) && P.v[i].norm() > 0;
    const bool same = std::memcmp(&P.drho[i], &ref.drho[i], sizeof(Real)) == 0 &&
                      std::memcmp(P.acc[i].data(), ref.acc[i].data(), sizeof(Real) * D) == 0 &&
                      std::memcmp(&P.signal[i], &ref.signal[i], sizeof(Real)) == 0;
    if (!same && differ++ < 3)
      ADD_FAILURE() << "particle " << i << ": drho " << P.drho[i] << " against " << ref.drho[i] << ", acc "
                    << P.acc[i].transpose() << " against " << ref.acc[i].transpose();
  }
  EXPECT_EQ(differ, 0u) << "of " << P.size() << " particles";
  EXPECT_GT(moving, P.size() / 10);  // a flow in motion, not a state at rest

  // the leapfrog's density-rate pass (physics/force_pairs.hpp's density_pairs) sums the
  // same (1.1) and diffusion as the force pass, bit for bit
  Particles<D> Q = P;
  for (auto& d : Q.drho) d = std::numeric_limits<Real>::quiet_NaN();
  density_rate_pass(Q, sim.neighbours(), sim.kernel(), sim.materials(), cfg.numerics, set.eta2, g, sim.domain());
  std::size_t rates_differ = 0, nonzero = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    nonzero += P.drho[i] != 0;
    if (std::memcmp(&P.drho[i], &Q.drho[i], sizeof(Real)) != 0 && rates_differ++ < 3)
      ADD_FAILURE() << "particle " << i << ": density-rate pass " << Q.drho[i] << " against the force pass's "
                    << P.drho[i];
  }
  EXPECT_EQ(rates_differ, 0u) << "of " << P.size() << " particles";
  EXPECT_GT(nonzero, P.size() / 10);
}

TEST(ForcePass, BatchedIsOnePairAtATimeTwoFluids2D) {
  expect_pass_matches_reference<2>(test::load_case(test::source_path("tests/cases/two_fluids_2d.yaml")), 200);
}

TEST(ForcePass, BatchedIsOnePairAtATimeArtificialTwoFluids2D) {
  expect_pass_matches_reference<2>(test::load_case(test::source_path("tests/cases/two_fluids_2d.yaml"),
                                                   {"numerics.viscosity.model=artificial",
                                                    "numerics.viscosity.alpha=0.05"}),
                                   200);
}

TEST(ForcePass, BatchedIsOnePairAtATimeDamBreak3D) {
  expect_pass_matches_reference<3>(test::load_case(test::source_path("cases/dam_break_3d.yaml"), {"dp=0.04"}), 40);
}

TEST(ForcePass, BatchedIsOnePairAtATimeViscoplasticBedStrip2D) {
  expect_pass_matches_reference<2>(test::load_case(test::source_path("cases/bed_strip_entrainment_2d.yaml")), 300);
}

}  // namespace
}  // namespace df
