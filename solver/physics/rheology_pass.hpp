// The rheology pass of the step: velocity gradient, strain rate (3.3), and each
// particle's laws (rheology/laws.hpp): mu_eff (3.2), tau_y (3.4)-(3.9), lambda (3.8), the
// yield flag of the phase change. A material's pair of laws is visited once per pass,
// outside the particle loop. With numerics.rheology_update: lagged the force pass gathers
// the velocity gradient on its own pairs (physics/force_pass.hpp) and rheology_laws_pass
// applies the laws after it, with no neighbour loop of their own.
#pragma once

#include "core/kernel.hpp"
#include "core/neighbour_list.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "physics/material.hpp"
#include "physics/operators.hpp"
#include "physics/pair_terms.hpp"

#include <cstdint>
#include <variant>
#include <vector>

namespace df {

namespace detail {
// Particle i's laws, from its shear rate (0 for a particle with no moving neighbour) and
// debris neighbours; writes the rheology's fields, and tau (3.1) from S where it is kept.
template <int D, class Flow, class Yield>
void apply_laws(Particles<D>& P, std::size_t i, const Material& mat, const LawContext& context, const Flow& flow,
                const Yield& yield, Real shear_rate, int debris_neighbours, const Mat<D>& S) {
  RheologyInput in;
  in.p = P.p[i];
  in.bed_lambda = mat.bed_lambda(P.rho[i], in.p);
  if (mat.pore) in.pore_ratio = pore::ratio(P.sigma_eff[i], in.p);
  in.shear_rate = shear_rate;
  in.debris_neighbours = debris_neighbours;
  const RheologyResult r = evaluate(flow, yield, context, in);
  P.shear_rate[i] = in.shear_rate;
  P.mu_eff[i] = r.mu_eff;
  P.tau_y[i] = r.tau_y;
  P.lambda[i] = r.lambda;
  P.yielded[i] = r.yielded;
  if (!P.tau.empty()) P.tau[i] = P.active[i] ? Mat<D>(2.0 * r.mu_eff * S) : Mat<D>::Zero();  // (3.1)
}
}  // namespace detail

namespace detail {
// fn(k, material, its law context, flow law, yield law) for each material, its pair of laws
// visited once, outside the particle loop fn runs
template <class Fn>
void for_each_material_laws(const std::vector<Material>& materials, Real yield_ratio, Fn&& fn) {
  for (std::size_t k = 0; k < materials.size(); ++k) {
    const Material& mat = materials[k];
    const LawContext context = mat.law_context(yield_ratio);
    std::visit([&](const auto& flow, const auto& yield) { fn(k, mat, context, flow, yield); }, mat.flow, mat.yield);
  }
}
}  // namespace detail

// Every non-boundary particle. Static sediment is evaluated too: its shear rate decides
// whether it yields (section 3.1). A particle with no moving neighbour (not active) goes
// through the same laws with zero shear rate. With `free_slip_walls` (walls.slip:
// coulomb) the walls and the static bed add nothing to a moving particle's velocity
// gradient: their shear is the friction (physics/basal_friction.hpp).
template <int D>
void rheology_pass(Particles<D>& P, const NeighbourList<D>& nlist, const WendlandC2<D>& kernel,
                   const std::vector<Material>& materials, Real yield_ratio, bool free_slip_walls = false) {
  const bool keep_tau = !P.tau.empty();  // the stress-tensor operator's tau (3.1)
  detail::for_each_material_laws(materials, yield_ratio, [&](std::size_t k, const Material& mat,
                                                             const LawContext& context, const auto& flow,
                                                             const auto& yield) {
    for_each_particle_balanced(nlist.ranges(), P.size(), [&](std::size_t i) {
      if (P.material[i] != k) return;
      const Phase ph = P.phase[i];
      if (ph == Phase::Boundary) {
        if (keep_tau) P.tau[i].setZero();
        return;
      }
      Mat<D> S = Mat<D>::Zero();
      Real shear_rate = 0;
      int debris = 0;
      if (P.active[i]) {
        // a moving particle sees the walls' no-slip velocity (its own at a free-slip
        // wall); a static bed particle the true velocities, which decide whether it yields
        const bool mobile = moves(ph);
        const VelocityGradient<D> grad_u =
            velocity_gradient(i, P, nlist, kernel, [&](std::size_t j) -> const Vec<D>& {
              if (!mobile || moves(P.phase[j])) return P.v[j];
              return free_slip_walls ? P.v[i] : P.v_wall[j];
            });
        S = terms::deviatoric_strain_rate<D>(grad_u.L);
        shear_rate = terms::equivalent_shear_rate<D>(S, grad_u.L.trace());
        debris = grad_u.fluid_neighbours;
      }
      detail::apply_laws(P, i, mat, context, flow, yield, shear_rate, debris, S);
    });
  });
}

// The laws alone (numerics.rheology_update: lagged), for the shear rates the force pass
// wrote to P.shear_rate and the debris neighbours it counted, at the state of that pass;
// P.mu_lag and P.lambda_lag take the results for the next force pass.
template <int D>
void rheology_laws_pass(Particles<D>& P, const std::vector<Material>& materials, Real yield_ratio,
                        const std::vector<std::uint16_t>& debris_neighbours) {
  detail::for_each_material_laws(materials, yield_ratio, [&](std::size_t k, const Material& mat,
                                                             const LawContext& context, const auto& flow,
                                                             const auto& yield) {
    for_each_particle(P.size(), [&](std::size_t i) {
      if (P.material[i] != k || P.phase[i] == Phase::Boundary) return;
      const bool active = P.active[i] != 0;
      detail::apply_laws(P, i, mat, context, flow, yield, active ? P.shear_rate[i] : 0.0,
                         active ? int{debris_neighbours[i]} : 0, Mat<D>(Mat<D>::Zero()));
      P.mu_lag[i] = P.mu_eff[i];
      P.lambda_lag[i] = P.lambda[i];
    });
  });
}

}  // namespace df
