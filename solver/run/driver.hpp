// The time loop: steps the solver, and whenever a sink's trigger fires hands the
// state to that sink. Sinks (VTK files, CSV, Catalyst) implement OutputSink; the loop
// knows nothing else about them.
#pragma once

#include "run/solver.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace df {

class OutputSink {
 public:
  virtual ~OutputSink() = default;
  virtual std::string name() const = 0;
  // Called once before the first step, with the initial state.
  virtual void begin(const StateView&) {}
  virtual void write(const StateView& state) = 0;
  // Called once after the last step (also after a stop), with the final state.
  virtual void end(const StateView&) {}
};

// When a sink is due: every `interval` of simulated time, every `steps` steps, or every
// `wall_seconds` of wall-clock time (any that is set).
struct Trigger {
  Real interval = 0;
  std::uint64_t steps = 0;
  double wall_seconds = 0;

  static Trigger every_time(Real dt) { return {dt, 0, 0}; }
  static Trigger every_steps(std::uint64_t n) { return {0, n, 0}; }
};

// Told after every step (progress lines, checks).
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_start(const Solver&) {}
  virtual void on_step(const Solver&) = 0;
  virtual void on_end(const Solver&) {}
};

enum class RunOutcome {
  Finished,  // reached time.end
  Stopped,   // the stop flag was raised (a signal): outputs due and a final write done
  Guarded,   // the guard found a blow-up: nothing more was written
};

class Driver {
 public:
  explicit Driver(Solver& solver) : solver_(solver) {}

  // `on_stop`: also written when the run is stopped (checkpoints); other sinks then
  // write only what is due.
  void add_sink(std::unique_ptr<OutputSink> sink, Trigger trigger, bool on_stop = false);
  void add_observer(StepObserver* observer) { observers_.push_back(observer); }
  // Checked after each step: when it becomes true the run stops after writing the
  // outputs that are due.
  void set_stop_flag(const std::atomic<bool>* flag) { stop_ = flag; }

  // `resume`: the solver was restored from a checkpoint whose outputs exist already, so
  // nothing is written before the first step and time triggers continue where they were.
  RunOutcome run(bool resume = false);

  // The guard's diagnosis after RunOutcome::Guarded.
  const std::string& guard_message() const { return guard_message_; }

 private:
  struct Entry {
    std::unique_ptr<OutputSink> sink;
    Trigger trigger;
    Real next_time = 0;
    std::uint64_t last_step = 0;
    bool written_once = false;
    double last_wall = 0;
    bool on_stop = false;
  };
  enum class Force { None, All, OnStop };
  bool due(Entry& e) const;
  void write_due(Force force);

  Solver& solver_;
  std::vector<Entry> sinks_;
  std::vector<StepObserver*> observers_;
  const std::atomic<bool>* stop_ = nullptr;
  std::string guard_message_;
  double wall_start_ = 0;
};

}  // namespace df
