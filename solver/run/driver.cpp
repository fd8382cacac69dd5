#include "run/driver.hpp"

#include <chrono>
#include <cmath>

namespace df {

namespace {
double wall_now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

void Driver::add_sink(std::unique_ptr<OutputSink> sink, Trigger trigger, bool on_stop) {
  Entry e;
  e.sink = std::move(sink);
  e.trigger = trigger;
  e.on_stop = on_stop;
  sinks_.push_back(std::move(e));
}

bool Driver::due(Entry& e) const {
  if (e.trigger.steps > 0 && solver_.step_count() % e.trigger.steps == 0) return true;
  if (e.trigger.interval > 0 && solver_.time() >= e.next_time - 1e-9 * e.trigger.interval) return true;
  if (e.trigger.wall_seconds > 0 && wall_now() - e.last_wall >= e.trigger.wall_seconds) return true;
  return false;
}

void Driver::write_due(Force force) {
  const auto wanted = [&](Entry& e) {
    if (e.written_once && e.last_step == solver_.step_count()) return false;
    return force == Force::All || (force == Force::OnStop && e.on_stop) || due(e);
  };
  bool any = false;
  for (auto& e : sinks_) any = any || wanted(e);
  if (!any) return;
  const StateView view = solver_.view();
  for (auto& e : sinks_) {
    if (!wanted(e)) continue;
    e.sink->write(view);
    e.written_once = true;
    e.last_step = solver_.step_count();
    e.last_wall = wall_now();
    if (e.trigger.interval > 0)
      while (e.next_time <= solver_.time() + 1e-9 * e.trigger.interval) e.next_time += e.trigger.interval;
  }
}

RunOutcome Driver::run(bool resume) {
  {
    const StateView initial = solver_.view();
    for (auto& e : sinks_) e.sink->begin(initial);
  }
  wall_start_ = wall_now();
  for (auto& e : sinks_) {
    e.last_wall = wall_start_;
    if (resume && e.trigger.interval > 0)  // the next output after the restored time
      e.next_time = (std::floor(solver_.time() / e.trigger.interval + 1e-9) + 1) * e.trigger.interval;
    if (resume) {
      e.written_once = true;  // the restored state's outputs were written before the stop
      e.last_step = solver_.step_count();
    }
  }
  // observers start their clocks first, so the initial outputs count in the run's wall time
  for (auto* o : observers_) o->on_start(solver_);
  if (!resume) write_due(Force::All);
  const Real end = solver_.config().time.end;
  RunOutcome outcome = RunOutcome::Finished;
  while (solver_.time() < end) {
    solver_.step();
    guard_message_ = solver_.guard_violation();
    if (!guard_message_.empty()) {
      for (auto* o : observers_) o->on_end(solver_);
      return RunOutcome::Guarded;  // nothing written of a state that is blowing up
    }
    for (auto* o : observers_) o->on_step(solver_);
    write_due(Force::None);
    if (stop_ && stop_->load()) {
      outcome = RunOutcome::Stopped;
      break;
    }
  }
  // the final state, for sinks that have not just written it; after a stop, only the
  // checkpoint (the outputs due were written above)
  write_due(outcome == RunOutcome::Stopped ? Force::OnStop : Force::All);
  const StateView final_view = solver_.view();
  for (auto& e : sinks_) e.sink->end(final_view);
  for (auto* o : observers_) o->on_end(solver_);
  return outcome;
}

}  // namespace df
