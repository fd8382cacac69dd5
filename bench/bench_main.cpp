// debrisflow-bench CASE [--threads N] [--steps S] [--set key=value ...]
// Builds the case, runs S steps (after one warm-up step) and prints one line:
// particles (fluid + boundary), steps, wall time, particle-steps per second,
// microseconds per particle-step, peak memory and bytes per particle (and the set-up's
// peak alone, before the first step), and the moving particles (fluid and mobilised
// sediment, at the end) with the microseconds per moving particle-step: the cost of a
// case with few walls against one with many. No output is written; the set-up is not
// timed.
#include "app_settings.hpp"
#include "core/parallel.hpp"
#include "core/state_view.hpp"
#include "core/types.hpp"
#include "run/solver.hpp"
#include "yaml/case_error.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::string file;
  int threads = 0;
  long steps = 200;
  std::vector<std::string> overrides;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--threads" && k + 1 < argc)
      threads = std::stoi(argv[++k]);
    else if (a == "--steps" && k + 1 < argc)
      steps = std::stol(argv[++k]);
    else if (a == "--set" && k + 1 < argc)
      overrides.emplace_back(argv[++k]);
    else if (file.empty())
      file = a;
    else {
      std::cerr << "usage: debrisflow-bench CASE [--threads N] [--steps S] [--set key=value ...]\n";
      return 2;
    }
  }
  if (file.empty()) {
    std::cerr << "usage: debrisflow-bench CASE [--threads N] [--steps S] [--set key=value ...]\n";
    return 2;
  }
  try {
    if (threads > 0) df::set_threads(threads);
    const df::CaseConfig cfg = df::app::read_run_case_file(file, overrides).cfg;  // output: is the app's
    auto solver = df::make_solver(cfg);
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const double setup_peak = static_cast<double>(ru.ru_maxrss) * 1024.0;  // the set-up's high-water mark
    // warm-up: first touch of every array
    solver->step();
    const auto t0 = std::chrono::steady_clock::now();
    for (long s = 0; s < steps; ++s) solver->step();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    getrusage(RUSAGE_SELF, &ru);
    const double peak = static_cast<double>(ru.ru_maxrss) * 1024.0;
    const double n = static_cast<double>(solver->particle_count());
    const double ps = n * static_cast<double>(steps) / wall;
    double moving = 0;  // fluid and mobilised sediment (the view's "state" is the phase)
    const df::StateView view = solver->view();
    if (const df::FieldView* state = view.find("state")) {
      const auto* phase = static_cast<const std::uint8_t*>(state->data);
      for (std::size_t i = 0; i < view.count; ++i) moving += df::moves(static_cast<df::Phase>(phase[i]));
    }
    std::printf(
        "%-20s %dD dp=%-8g threads=%d particles=%-8.0f steps=%-5ld wall=%7.2fs  %6.3f Mparticle-steps/s  "
        "%7.3f us/particle-step  peak=%7.1f MiB  %5.0f B/particle  set-up=%5.0f B/particle  moving=%-8.0f "
        "%7.3f us/moving-particle-step\n",
        cfg.name.c_str(), cfg.dimension, cfg.dp, df::max_threads(), n, steps, wall, ps / 1e6, 1e6 / ps,
        peak / (1024.0 * 1024.0), peak / n, setup_peak / n, moving,
        moving > 0 ? 1e6 * wall / (moving * static_cast<double>(steps)) : 0.0);
  } catch (const df::CaseError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
