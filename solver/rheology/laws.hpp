// The material laws as values: a flow law (mu_eff from the shear rate and the yield
// stress) and a yield law (tau_y from the pressure and the pore-pressure ratio), each a
// small struct in its own header, held by a material in a std::variant. A pass visits a
// material's pair of laws once and calls evaluate() for each of its particles, so the
// laws are fixed at compile time inside the loop.
//
// A new law: its header here (a struct with the members of its neighbours: stress,
// lambda, tan_friction), one line in
// the variant below, its block in config/case_reader.cpp (read_yield or read_flow), a test.
#pragma once

#include "core/types.hpp"
#include "rheology/constant_yield.hpp"
#include "rheology/drucker_prager.hpp"
#include "rheology/formulas.hpp"
#include "rheology/hbp.hpp"
#include "rheology/mohr_coulomb.hpp"
#include "rheology/newtonian.hpp"
#include "rheology/no_yield.hpp"

#include <type_traits>
#include <variant>

namespace df {

using FlowLaw = std::variant<Newtonian, HBP>;
using YieldLaw = std::variant<NoYield, ConstantYield, MohrCoulomb, DruckerPrager>;

inline bool viscoplastic(const FlowLaw& flow) {
  return std::visit([](const auto& f) { return std::decay_t<decltype(f)>::viscoplastic; }, flow);
}

// What a particle brings to its rheology.
struct RheologyInput {
  Real shear_rate = 0;        // g = sqrt(2 D:D); 0 for a particle with no moving neighbour
  Real p = 0;                 // total pressure
  Real bed_lambda = 0;        // a bed's pore-pressure ratio (3.8), 0 for other materials
  int debris_neighbours = 0;  // fluid particles in its support
  Real pore_ratio = -1;       // an evolving pore pressure's ratio 1 - sigma'/p; < 0: none
};

struct RheologyResult {
  Real mu_eff = 0;
  Real tau_y = 0;
  Real lambda = 0;
  bool yielded = false;
};

// Which yielding particles (3.9) softens: bed particles with pore pressure and debris in
// their support, or (sediment.softening: yielding) every yielding bed particle.
struct SofteningRule {
  bool bed = false;
  bool without_debris = false;

  bool applies(bool yielded, int debris_neighbours, Real lambda) const {
    return bed && yielded && lambda > 0 && (debris_neighbours > 0 || without_debris);
  }
};

// The constants of a material that its laws need besides their own.
struct LawContext {
  Real K = 0;              // consistency rho_0 nu
  Real yield_ratio = 0.8;  // phase_change.yield_stress_ratio
  SofteningRule softening;
};

// mu_eff (3.2), tau_y (3.4)-(3.5) with the softening (3.9), lambda, and the yield test of
// the phase change (section 3.1) with the viscosity actually used (after any cap).
template <class Flow, class Yield>
RheologyResult evaluate(const Flow& flow, const Yield& yield, const LawContext& c, const RheologyInput& in) {
  RheologyResult r;
  const Real g = in.shear_rate;
  if constexpr (!Flow::viscoplastic) {
    r.mu_eff = flow.viscosity(g, 0.0, c.K);
    r.lambda = in.bed_lambda;
    r.yielded = g > 0;
  } else {
    r.lambda = yield.lambda(in.bed_lambda, in.pore_ratio);
    r.tau_y = yield.stress(in.p, r.lambda, false);
    r.mu_eff = flow.viscosity(g, r.tau_y, c.K);
    r.yielded = rheology::is_yielded(r.mu_eff * g, r.tau_y, c.yield_ratio, g);
    if (c.softening.applies(r.yielded, in.debris_neighbours, r.lambda)) {  // softening (3.9)
      r.tau_y = yield.stress(in.p, r.lambda, true);
      r.mu_eff = flow.viscosity(g, r.tau_y, c.K);
    }
  }
  return r;
}

}  // namespace df
