// What limited the time step over a run, the largest effective viscosity and viscous
// number nu_max dt / h^2, and how often the mu_eff cap bound: summarised in the run log at
// the end (and when the guard stops a run). With the Verlet scheme a viscous number above
// kVerletViscousLimit is warned of: its leapfrog amplifies the viscous modes between its
// Euler steps (docs/model.md, "Time integration").
#pragma once

#include "run/driver.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace df::app {

class RunStats final : public StepObserver {
 public:
  // The largest viscous number Verlet ran at without its noise growing in our runs: the
  // gate release's plug (mu_max 2000) ran clean at 0.012 (dp 0.1) and blew up at 0.094 (dp
  // 0.0125); docs/model.md.
  static constexpr double kVerletViscousLimit = 0.02;

  explicit RunStats(bool verlet = false) : verlet_(verlet) {}
  void on_step(const Solver& s) override;
  std::vector<std::string> summary() const;

 private:
  std::uint64_t steps_ = 0;
  std::uint64_t limited_[3] = {0, 0, 0};  // force, acoustic, viscous
  double dt_min_ = 0, dt_max_ = 0;
  bool verlet_ = false;
  double nu_max_ = 0;
  double viscous_number_ = 0;  // largest nu_max dt / h^2
  std::uint64_t capped_steps_ = 0;
  std::size_t capped_max_ = 0;
  std::uint64_t mobilised_ = 0, deposited_ = 0;
};

}  // namespace df::app
