// The force pass of the step: continuity (1.1) with density diffusion and the momentum
// equation (1.2), gathered per particle: its neighbours taken as a batch, the arithmetic
// every pair needs done in vectorised loops (physics/force_pairs.hpp), then summed in the
// neighbours' order. The viscous term and the artificial viscosity are chosen once per
// pass (one std::visit outside the loop) and fixed at compile time inside it.
#pragma once

#include "config/case_config.hpp"
#include "core/domain.hpp"
#include "core/kernel.hpp"
#include "core/neighbour_list.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "physics/basal_friction.hpp"
#include "physics/flow_columns.hpp"
#include "physics/force_pairs.hpp"
#include "physics/material.hpp"
#include "physics/pair_terms.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <variant>
#include <vector>

namespace df {

// The viscous term of (1.2).
namespace viscous {
struct None {};
struct Morris {};        // with the particles' mu_eff (viscoplastic, viscous_operator: morris)
struct StressTensor {};  // the paper's m_j (tau_i + tau_j)/(rho_i rho_j) grad W
struct Laminar {};       // Lo & Shao, with the materials' nu
}  // namespace viscous

using ViscousTerm = std::variant<viscous::None, viscous::Morris, viscous::StressTensor, viscous::Laminar>;
using ArtificialTerm = std::variant<std::false_type, std::true_type>;

inline ViscousTerm viscous_term(const NumericsConfig& num, bool viscoplastic) {
  if (viscoplastic)
    return num.viscous_operator == ViscousOperator::Morris ? ViscousTerm{viscous::Morris{}}
                                                           : ViscousTerm{viscous::StressTensor{}};
  if (num.viscosity == ViscosityModel::Laminar) return viscous::Laminar{};
  return viscous::None{};
}

template <int D>
struct ForceSettings {
  const NumericsConfig* numerics = nullptr;
  bool viscoplastic = false;  // some material is viscoplastic: viscous stress from mu_eff
  Real eta2 = 0;              // 0.01 h^2
  BasalFriction friction;     // walls.slip: coulomb (free-slip walls with Coulomb friction)
  // when set (phase_change.criterion: stress), the force each moving particle puts on the
  // static bed (zero for the others): along the bed (x, and y in 3-D) the reaction of its
  // friction, in z the normal force sigma_n times its share of the bed's area
  std::vector<Vec<D>>* bed_force = nullptr;
  // when set (walls.turbulence_column > 0), the columns and their depth-averaged
  // velocities U, whose |U|^2 Voellmy's resistance takes (physics/flow_columns.hpp)
  const FlowColumns<D>* columns = nullptr;
  const std::vector<Vec<D>>* column_velocity = nullptr;
  // when set (numerics.rheology_update: lagged), the pass takes the last evaluation's
  // viscosities and lambdas (P.mu_lag, P.lambda_lag) and sums each non-boundary particle's
  // velocity gradient on its own pairs, as physics/rheology_pass.hpp does: its equivalent
  // shear rate to P.shear_rate, its debris neighbours here, for rheology_laws_pass
  std::vector<std::uint16_t>* debris_neighbours = nullptr;
  // false: drho/dt is not summed here (the leapfrog takes it from density_rate_pass, after
  // its kick, and never reads this pass's: P.drho is then 0), and a wall or static bed
  // particle with no velocity gradient to sum has nothing to compute
  bool density_rate = true;
};

namespace detail {
// What the force pass and the density-rate pass take of the case, and particle i's
// share of the pair inputs that both compute.
template <int D>
struct PassConstants {
  DiffusionModel diff = DiffusionModel::None;
  Real delta_h = 0;
  bool extrapolated = false;
  ForcePairInputs<D> inputs;  // the pass's part

  PassConstants(const NumericsConfig& num, const WendlandC2<D>& kernel, Real eta2, const Vec<D>& g,
                const Domain<D>& domain) {
    const Real h = kernel.h();
    diff = num.delta > 0 ? num.diffusion : DiffusionModel::None;
    delta_h = num.delta * h;
    extrapolated = num.boundary == BoundaryModel::Extrapolated;
    // Fourtakas' hydrostatic density difference: gravity along a periodic axis is held
    // by shear, not by a pressure gradient (a periodic axis cannot carry one)
    Vec<D> g_hydro = g;
    for (int a = 0; a < D; ++a)
      if (domain.periodic[static_cast<std::size_t>(a)]) g_hydro[a] = 0;
    inputs.h = h;
    inputs.eta2 = eta2;
    // the physical viscous operators: a regulariser 100 times smaller than the 0.01 h^2 of
    // the artificial terms (which weakens them by 1-2 % at r ~ dp); pressure keeps
    // particles apart, so r^2 never comes near it
    inputs.eta2_visc = 1e-2 * eta2;
    inputs.fourtakas = diff == DiffusionModel::Fourtakas;
    inputs.g_hydro = g_hydro;
  }
  // walls (boundary and static bed) take no diffusion from each other, only from moving
  // particles of their material
  bool diffuses(Phase ph_i) const { return diff != DiffusionModel::None && ph_i != Phase::Boundary; }
  // nothing to integrate: drho, acceleration and signal zero
  bool idle(const Particles<D>& P, std::size_t i) const {
    return !P.active[i] || (extrapolated && P.phase[i] == Phase::Boundary);
  }
  ForcePairInputs<D> of_particle(const Particles<D>& P, std::size_t i, const Material& mi) const {
    ForcePairInputs<D> in = inputs;
    const Real c_i = mi.eos.c0();
    in.vi = P.v[i];
    in.material_i = P.material[i];
    in.rho_i = P.rho[i];
    in.inv_rho_i = P.inv_rho[i];
    in.p_i = P.p[i];
    in.delta_h_c0 = diffuses(P.phase[i]) ? delta_h * c_i : 0.0;
    in.rho0_c2 = mi.eos.rho0() / (c_i * c_i);
    return in;
  }
};
}  // namespace detail

template <int D>
void force_pass(Particles<D>& P, const NeighbourList<D>& nlist, const WendlandC2<D>& kernel,
                const std::vector<Material>& materials, const ForceSettings<D>& set, const Vec<D>& g,
                const Domain<D>& domain) {
  const NumericsConfig& num = *set.numerics;
  const detail::PassConstants<D> pass(num, kernel, set.eta2, g, domain);
  const Real eta2_visc = pass.inputs.eta2_visc;
  bool one_sound_speed = true, one_viscosity = true;
  for (const auto& m : materials) {
    one_sound_speed = one_sound_speed && m.eos.c0() == materials[0].eos.c0();
    one_viscosity = one_viscosity && m.nu == materials[0].nu;
  }
  const ArtificialTerm artificial_term = num.alpha > 0 ? ArtificialTerm{std::true_type{}} : ArtificialTerm{};
  const BasalFriction& friction = set.friction;
  const bool wall_velocity = !friction.on && !P.v_wall.empty();  // walls show P.v_wall in the viscous term
  const bool lagged = set.debris_neighbours != nullptr;
  // the wall particles of smooth surfaces (side_walls: smooth): free slip, no friction
  const std::uint8_t* smooth_wall = P.smooth_wall.empty() ? nullptr : P.smooth_wall.data();
  const std::vector<Real>& mu_eff = lagged ? P.mu_lag : P.mu_eff;
  const std::vector<Real>& lambda = lagged ? P.lambda_lag : P.lambda;
  std::visit(
      [&](auto visc, auto artificial_flag) {
        using V = decltype(visc);
        constexpr bool artificial = decltype(artificial_flag)::value;
        constexpr bool morris = std::is_same_v<V, viscous::Morris>;
        constexpr bool tensor = std::is_same_v<V, viscous::StressTensor>;
        constexpr bool laminar = std::is_same_v<V, viscous::Laminar>;
        for_each_particle_balanced(nlist.ranges(), P.size(), [&](std::size_t i) {
          const Phase ph_i = P.phase[i];
          const bool mobile_i = moves(ph_i);
          const Vec<D> vi = P.v[i];
          const Real rho_i = P.rho[i];
          const Real inv_rho_i = P.inv_rho[i];
          const Real p_i = P.p[i];
          const Material& mi = materials[P.material[i]];
          const Real c_i = mi.eos.c0();
          const Mat<D> tau_i = tensor ? P.tau[i] : Mat<D>::Zero();
          const Real mu_i = morris || tensor ? mu_eff[i] : 0.0;
          const bool density = set.density_rate;
          const bool diffuses = pass.diffuses(ph_i);
          const bool gradient = lagged && ph_i != Phase::Boundary;
          std::vector<Vec<D>>* bed_force = set.bed_force;
          if (bed_force) (*bed_force)[i].setZero();
          if (pass.idle(P, i) || (!density && !mobile_i && !gradient)) {
            P.drho[i] = 0;
            P.acc[i].setZero();
            P.signal[i] = 0;
            return;
          }

          static thread_local NeighbourBatch<D> batch;
          static thread_local ForcePairs<D> pairs;
          nlist.gather(i, P.x, batch);
          batch.gradient_factors(kernel);
          ForcePairInputs<D> in = pass.of_particle(P, i, mi);
          if (!density) in.delta_h_c0 = 0;  // no diffusion terms
          in.wall_velocity = wall_velocity;
          in.mu_i = mu_i;
          in.mu_eff = mu_eff.data();
          in.gradient = gradient;
          in.mobile_i = mobile_i;
          in.free_slip_walls = friction.on;
          if constexpr (artificial)
            if (one_sound_speed && mobile_i) in.minus_alpha_c = -num.alpha * c_i;
          in.viscous_velocity = (morris || laminar) && mobile_i;
          in.morris = morris && mobile_i;
          in.laminar = laminar && one_viscosity && mobile_i;
          in.nu = mi.nu;
          force_pairs(P, batch, in, pairs);
          if (in.gradient) {  // the lagged rheology's grad u (3.3) and debris neighbours (3.9)
            Mat<D> grad_u;
            for (int a = 0; a < D; ++a)
              for (int b = 0; b < D; ++b) grad_u(a, b) = pairs.grad_u[a][b];
            const Mat<D> S = terms::deviatoric_strain_rate<D>(grad_u);
            P.shear_rate[i] = terms::equivalent_shear_rate<D>(S, grad_u.trace());
            std::uint16_t debris = 0;
            for (std::size_t k = 0; k < batch.n; ++k) debris += pairs.phase[k] == Phase::Fluid;
            (*set.debris_neighbours)[i] = debris;
          }

          Real drho = 0;
          Vec<D> acc = Vec<D>::Zero();
          BasalFriction::Wall<D> wall;  // the walls around i, for the basal friction
          BasalFriction::Wall<D> bed;   // the static bed around i, the same
          Real signal = 0;
          // pair k's share, a lambda called in a loop: g++ 12 compiles the body far better
          // so than written in the loop (the 3-D dam break 1.65 times faster, portable
          // build; the same arithmetic in the same order: bit for bit the same results)
          const auto add_pair = [&](std::size_t k) {
            [[maybe_unused]] const std::size_t j = batch.j[k];
            const Phase ph_j = pairs.phase[k];
            const bool mobile_j = moves(ph_j);
            if (!mobile_i && !mobile_j) return;  // two walls: nothing happens
            if (density) add_density_rate(drho, pairs, k, diffuses);  // (1.1)
            if (!mobile_i) return;

            Vec<D> grad, v_visc;
            for (int a = 0; a < D; ++a) {
              grad[a] = pairs.grad[a][k];
              v_visc[a] = pairs.visc[a][k];
            }
            const Real mu = pairs.mu[k];
            signal = std::max(signal, std::abs(mu));
            acc += pairs.pressure[k] * grad;  // (1.2), pressure
            const Real m_j = pairs.mass[k];
            const Real inv_rho_j = pairs.inv_rho[k];
            const bool coulomb_wall = friction.on && !mobile_j;
            if (coulomb_wall) {  // a free-slip wall or bed: its shear is the friction, below
              if (ph_j != Phase::Boundary)
                bed.add(m_j * inv_rho_j, grad, p_i, pairs.p[k]);
              else if (!(smooth_wall && smooth_wall[j]))  // a smooth wall's shear is nothing
                wall.add(m_j * inv_rho_j, grad, p_i, pairs.p[k]);
            } else if constexpr (morris) {
              // (1.2), viscous term; a wall (boundary or static bed) mirrors mu_eff and shows
              // its no-slip velocity
              acc += pairs.viscous[k] * v_visc;
            } else if constexpr (tensor) {
              // (1.2) as the paper writes it; a wall mirrors the stress of the particle facing it
              const Mat<D> tau_sum = mobile_j ? Mat<D>(tau_i + P.tau[j]) : Mat<D>(2.0 * tau_i);
              acc += terms::stress<D>(m_j, tau_sum, inv_rho_i, inv_rho_j, grad);
            } else if constexpr (laminar) {
              if (one_viscosity) {
                acc += pairs.viscous[k] * v_visc;
              } else {
                const Real nu = 0.5 * (mi.nu + materials[P.material[j]].nu);
                acc += terms::laminar_viscosity<D>(m_j, nu, rho_i, pairs.rho[k], batch.F[k], batch.r2[k], eta2_visc,
                                                   v_visc);
              }
            }
            if constexpr (artificial) {
              if (coulomb_wall) return;  // free slip: no drag but the friction
              if (one_sound_speed) {
                acc += pairs.artificial[k] * grad;
              } else {
                const Real c_bar = 0.5 * (c_i + materials[P.material[j]].eos.c0());
                acc += terms::artificial_viscosity<D>(m_j, num.alpha, c_bar, 0.5 * (rho_i + pairs.rho[k]), mu, grad);
              }
            }
          };
          if (!mobile_i) {  // a wall or static bed: (1.1) from the moving neighbours alone
            if (density)
              for (std::size_t k = 0; k < batch.n; ++k)
                if (moves(pairs.phase[k])) add_density_rate(drho, pairs, k, diffuses);
          } else if (density && !friction.on && !tensor && (!artificial || one_sound_speed) &&
                     (!laminar || one_viscosity)) {
            // add_pair's arithmetic, in its order, with what it asks of each pair fixed
            // for the whole loop and the arrays in locals: bit for bit add_pair's sums
            // (the sum's share of the 2-D dam break's time 29 % with add_pair, 22-25 %
            // with this; docs/performance.md)
            const std::size_t n = batch.n;
            const Real* __restrict mu = pairs.mu.data();
            const Real* __restrict pres = pairs.pressure.data();
            const Real* __restrict art = pairs.artificial.data();
            const Real* __restrict viscous = pairs.viscous.data();
            const Real* __restrict grad[D];
            const Real* __restrict vv[D];
            for (int a = 0; a < D; ++a) {
              grad[a] = pairs.grad[a].data();
              vv[a] = pairs.visc[a];
            }
            Real a_sum[D];
            for (int a = 0; a < D; ++a) a_sum[a] = 0;
            for (std::size_t k = 0; k < n; ++k) {
              add_density_rate(drho, pairs, k, diffuses);  // (1.1)
              signal = std::max(signal, std::abs(mu[k]));
              for (int a = 0; a < D; ++a) a_sum[a] += pres[k] * grad[a][k];
              if constexpr (morris || laminar)
                for (int a = 0; a < D; ++a) a_sum[a] += viscous[k] * vv[a][k];
              if constexpr (artificial)
                for (int a = 0; a < D; ++a) a_sum[a] += art[k] * grad[a][k];
            }
            for (int a = 0; a < D; ++a) acc[a] = a_sum[a];
          } else {
            for (std::size_t k = 0; k < batch.n; ++k) add_pair(k);
          }
          if (friction.on && mobile_i && (wall.weight > 0 || bed.weight > 0)) {  // next to a wall or bed
            const Real sigma_eff = mi.pore ? P.sigma_eff[i] : -1.0;  // an evolving pore pressure: sigma'
            const Real lambda_i = lambda.empty() ? 0.0 : lambda[i];  // none without a viscoplastic material
            const Real speed2 =
                set.columns ? (*set.column_velocity)[set.columns->of(P.x[i])].squaredNorm() : Real(-1.0);
            acc += friction.acceleration<D>(wall, vi, lambda_i, rho_i, friction.tan_phi, friction.g_over_xi,
                                            sigma_eff, speed2);
            const Real tan_bed = mi.surface_tan_phi > 0 ? mi.surface_tan_phi : friction.tan_phi;
            const Vec<D> a_bed = friction.acceleration<D>(bed, vi, lambda_i, rho_i, tan_bed, friction.bed_g_over_xi,
                                                          sigma_eff, speed2);
            acc += a_bed;
            if (bed_force) {  // the friction's reaction along the bed, the normal force into it
              (*bed_force)[i] = -P.mass[i] * a_bed;
              (*bed_force)[i][D - 1] = friction.normal_force<D>(bed, P.mass[i] * inv_rho_i);
            }
          }
          P.drho[i] = drho;
          P.acc[i] = mobile_i ? Vec<D>(acc + g) : Vec<D>::Zero();
          P.signal[i] = signal;
        });
      },
      viscous_term(num, set.viscoplastic), artificial_term);
}

// drho/dt alone, (1.1) with the density diffusion, summed as the force pass sums it (the
// same pairs, terms and order): for the leapfrog's density, taken after its kick.
template <int D>
void density_rate_pass(Particles<D>& P, const NeighbourList<D>& nlist, const WendlandC2<D>& kernel,
                       const std::vector<Material>& materials, const NumericsConfig& num, Real eta2,
                       const Vec<D>& g, const Domain<D>& domain) {
  const detail::PassConstants<D> pass(num, kernel, eta2, g, domain);
  for_each_particle_balanced(nlist.ranges(), P.size(), [&](std::size_t i) {
    if (pass.idle(P, i)) {
      P.drho[i] = 0;
      return;
    }
    static thread_local NeighbourBatch<D> batch;
    static thread_local ForcePairs<D> pairs;
    nlist.gather(i, P.x, batch);
    batch.gradient_factors(kernel);
    density_pairs(P, batch, pass.of_particle(P, i, materials[P.material[i]]), pairs);
    const bool mobile_i = moves(P.phase[i]), diffuses = pass.diffuses(P.phase[i]);
    Real drho = 0;
    for (std::size_t k = 0; k < batch.n; ++k)
      if (mobile_i || moves(pairs.phase[k])) add_density_rate(drho, pairs, k, diffuses);
    P.drho[i] = drho;
  });
}

}  // namespace df
