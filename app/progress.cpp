#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace df::app {

namespace {

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  std::ostringstream o;
  if (s >= 3600) o << s / 3600 << "h";
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld", (s / 60) % 60, s % 60);
  o << buf;
  return o.str();
}

}  // namespace

Progress::Progress(RunLog& log, bool quiet) : log_(log), quiet_(quiet), tty_(isatty(STDOUT_FILENO) != 0) {}

void Progress::on_start(const Solver& s) {
  start_ = last_ = std::chrono::steady_clock::now();
  t0_ = s.time();
  step0_ = s.step_count();
}

double Progress::wall_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Progress::line(const Solver& s) const {
  const double wall = wall_seconds();
  const double end = s.config().time.end;
  const double done = s.time() - t0_;
  const double rate = wall > 0 ? static_cast<double>(s.step_count() - step0_) / wall : 0;
  const double left = done > 0 ? (end - s.time()) / done * wall : NAN;
  char buf[200];
  std::snprintf(buf, sizeof buf, "t = %.4g / %.4g s  step %llu  dt %.2e s  %.0f steps/s  %zu particles  left %s",
                s.time(), end, static_cast<unsigned long long>(s.step_count()), s.last_step().dt, rate,
                s.particle_count(), clock_text(left).c_str());
  return buf;
}

void Progress::estimates(const Solver& s) {
  const std::uint64_t done = s.step_count() - step0_;
  const double end = s.config().time.end;
  if (done == 1) {
    const double dt = s.last_step().dt;
    steps_expected_ = dt > 0 ? (end - t0_) / dt : NAN;
    char buf[240];
    std::snprintf(buf, sizeof buf, "  about %.3g steps to t = %.4g s (first time step %.3g s)%s", steps_expected_, end,
                  dt, steps_expected_ > kLongRun ? ": a long run; its wall time is estimated after 100 steps" : "");
    if (shown_) std::cout << "\r\033[K" << std::flush;
    log_.line(buf);
  } else if (done == kEstimateSteps && s.time() < end) {
    const double wall = wall_seconds();
    // by steps (the time step may shrink later) and by simulated time, the larger
    const double by_steps = steps_expected_ / static_cast<double>(done) * wall;
    const double by_time = (end - t0_) / (s.time() - t0_) * wall;
    if (shown_) std::cout << "\r\033[K" << std::flush;
    log_.line("  estimated wall time: " + clock_text(std::max(by_steps, by_time)) + " (from the first " +
              std::to_string(kEstimateSteps) + " steps, " + clock_text(wall) + ")");
  }
}

void Progress::on_step(const Solver& s) {
  estimates(s);
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  const double every = tty_ ? 0.5 : 5.0;
  if (since < every) return;
  last_ = now;
  const std::string text = line(s);
  log_.file_only(text);
  if (quiet_) return;
  if (tty_) {
    std::cout << "\r\033[K" << text << std::flush;
    shown_ = true;
  } else {
    std::cout << text << '\n' << std::flush;
  }
}

void Progress::on_end(const Solver&) {
  if (shown_) std::cout << "\r\033[K" << std::flush;
}

}  // namespace df::app
