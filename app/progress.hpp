// The progress line of a long run: simulated time / end, steps, steps per second and
// the estimated time left. Updated in place on a terminal, printed every few seconds
// otherwise. After the first step it says how many steps the run will take (time.end
// over the first time step), warning when that is over kLongRun, and after the first
// kEstimateSteps steps the wall time they predict for the whole run.
#pragma once

#include "run/driver.hpp"
#include "run_log.hpp"

#include <chrono>

namespace df::app {

class Progress final : public StepObserver {
 public:
  Progress(RunLog& log, bool quiet);
  void on_start(const Solver& s) override;
  void on_step(const Solver& s) override;
  void on_end(const Solver& s) override;

  double wall_seconds() const;

  static constexpr double kLongRun = 100000;  // steps
  static constexpr std::uint64_t kEstimateSteps = 100;

 private:
  std::string line(const Solver& s) const;
  void estimates(const Solver& s);

  RunLog& log_;
  bool quiet_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_;
  double t0_ = 0;
  std::uint64_t step0_ = 0;
  bool shown_ = false;
  double steps_expected_ = 0;
};

}  // namespace df::app
