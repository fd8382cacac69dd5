#include "state/guard.hpp"

#include "core/parallel.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace df {

template <int D>
std::string guard_violation(const GuardConfig& g, const Particles<D>& P, const std::vector<Material>& materials,
                            Real expected_max_speed, const StepCounters& c) {
  if (!g.enabled) return {};
  const std::size_t n = P.size();
  const Real speed2 = std::pow(g.speed_factor * expected_max_speed, 2);
  enum Why : int { None = 0, NonFinite, Density, Speed };
  const auto why = [&](std::size_t i) -> int {
    // a wall or static bed far from anything moving (Particles::active) holds the state its
    // last evaluation gave it, checked then: nothing of it changes while it is idle
    if (!P.active.empty() && !P.active[i] && !moves(P.phase[i])) return None;
    if (!P.x[i].allFinite() || !P.v[i].allFinite() || !std::isfinite(P.rho[i]) || !std::isfinite(P.p[i]))
      return NonFinite;
    if (std::abs(P.rho[i] / materials[P.material[i]].eos.rho0() - 1) > g.density_band) return Density;
    if (moves(P.phase[i]) && P.v[i].squaredNorm() > speed2) return Speed;
    return None;
  };
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  const std::size_t bad = reduce_min<std::size_t>(n, none, [&](std::size_t i) { return why(i) ? i : none; });
  if (bad == none) return {};
  const Material& mat = materials[P.material[bad]];
  std::ostringstream msg;
  msg << "guard: step " << c.steps << ", t = " << c.time << " s: particle " << P.id[bad] << " ("
      << phase_name(P.phase[bad]) << ", material " << mat.name << ") ";
  switch (why(bad)) {
    case NonFinite: msg << "has a non-finite position, velocity or density"; break;
    case Density:
      msg << "has density " << P.rho[bad] << " kg/m^3, outside " << mat.eos.rho0() << " +- " << 100 * g.density_band
          << " % (guard.density_band)";
      break;
    default:
      msg << "moves at " << P.v[bad].norm() << " m/s, over " << g.speed_factor << " x the expected "
          << expected_max_speed << " m/s (guard.speed_factor)";
  }
  return msg.str();
}

template std::string guard_violation<2>(const GuardConfig&, const Particles<2>&, const std::vector<Material>&, Real,
                                        const StepCounters&);
template std::string guard_violation<3>(const GuardConfig&, const Particles<3>&, const std::vector<Material>&, Real,
                                        const StepCounters&);

}  // namespace df
