#include "run_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace df::app {

void RunStats::on_step(const Solver& s) {
  const StepInfo& info = s.last_step();
  if (steps_ == 0) dt_min_ = dt_max_ = info.dt;
  ++steps_;
  dt_min_ = std::min(dt_min_, info.dt);
  dt_max_ = std::max(dt_max_, info.dt);
  const double limits[3] = {info.dt_force, info.dt_acoustic, info.dt_viscous};
  ++limited_[std::min_element(limits, limits + 3) - limits];
  nu_max_ = std::max(nu_max_, info.nu_max);
  if (info.dt_viscous > 0 && std::isfinite(info.dt_viscous))
    viscous_number_ = std::max(viscous_number_, info.dt / info.dt_viscous);  // nu_max dt / h^2
  if (info.capped > 0) ++capped_steps_;
  capped_max_ = std::max(capped_max_, info.capped);
  mobilised_ += info.mobilised;
  deposited_ += info.deposited;
}

std::vector<std::string> RunStats::summary() const {
  std::vector<std::string> out;
  if (steps_ == 0) return out;
  char buf[300];
  const double n = static_cast<double>(steps_);
  std::snprintf(buf, sizeof buf,
                "time step %.3g to %.3g s, limited by force %.0f %%, acoustic %.0f %%, viscous %.0f %% of steps",
                dt_min_, dt_max_, 100 * limited_[0] / n, 100 * limited_[1] / n, 100 * limited_[2] / n);
  out.emplace_back(buf);
  if (nu_max_ > 0) {
    std::snprintf(buf, sizeof buf,
                  "largest effective kinematic viscosity of a mobile particle: %.3g m^2/s (viscous number nu dt/h^2 "
                  "up to %.3g)",
                  nu_max_, viscous_number_);
    out.emplace_back(buf);
    if (verlet_ && viscous_number_ > kVerletViscousLimit) {
      std::snprintf(buf, sizeof buf,
                    "warning: Verlet at a viscous number of %.3g (above %.2g): its leapfrog amplifies the viscous "
                    "modes between Euler steps; use numerics.integrator: symplectic (docs/model.md)",
                    viscous_number_, kVerletViscousLimit);
      out.emplace_back(buf);
    }
    if (capped_steps_ > 0)
      std::snprintf(buf, sizeof buf, "mu_max cap reached in %llu steps (%.1f %%), by up to %zu particles at once",
                    static_cast<unsigned long long>(capped_steps_), 100 * capped_steps_ / n, capped_max_);
    else
      std::snprintf(buf, sizeof buf, "mu_max cap never reached");
    out.emplace_back(buf);
  }
  if (mobilised_ + deposited_ > 0) {
    std::snprintf(buf, sizeof buf, "phase change: %llu mobilisations, %llu depositions",
                  static_cast<unsigned long long>(mobilised_), static_cast<unsigned long long>(deposited_));
    out.emplace_back(buf);
  }
  return out;
}

}  // namespace df::app
