#include "run_command.hpp"

#include "app_settings.hpp"
#include "checkpoint/checkpoint_sink.hpp"
#include "config/case_reader.hpp"
#include "core/parallel.hpp"
#include "csv/diagnostics_csv.hpp"
#include "insitu_setup.hpp"
#include "machine_memory.hpp"
#include "progress.hpp"
#include "restart.hpp"
#include "run/driver.hpp"
#include "run/solver.hpp"
#include "run_directory.hpp"
#include "run_log.hpp"
#include "run_stats.hpp"
#include "signals.hpp"
#include "vtk/vtp_series_writer.hpp"
#include "yaml/case_error.hpp"

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace df::app {

namespace {

std::string fmt(double v, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// What the run starts from: a fresh case, or a checkpoint of an earlier run.
struct Start {
  CaseConfig cfg;
  AppSettings settings;  // in situ, checkpoints, output
  checkpoint::CaseSource source;
  std::unique_ptr<Solver> solver;
  std::filesystem::path dir;
  std::optional<double> resume_time;
  std::vector<std::string> notes;
  InsituPlan insitu_plan;
  RunEstimate estimate;
  double start_rss = 0;  // the process's resident set when the estimate was made
};

// The pipelines (a missing script stops here), then the particles and memory the case
// asks for, refused before anything is built when they do not fit (a mistaken dp).
void plan_and_check(const RunOptions& opt, Start& s) {
  try {
    s.insitu_plan = plan_insitu(s.cfg, s.settings.insitu, opt);
  } catch (const std::runtime_error& e) {
    throw CaseError(e.what());
  }
  s.estimate = estimate_run(s.cfg, s.settings.output.vtk);
  s.estimate.insitu = insitu_memory_estimate(s.insitu_plan, s.settings.insitu);
  s.start_rss = resident_memory();
  check_memory(s.cfg, s.estimate, opt.max_memory);
  s.notes.push_back(describe(s.estimate));
}

// Fresh run: the case is read and built; errors exit with 2 before any output.
int start_fresh(const RunOptions& opt, Start& s) {
  try {
    RunCase rc = read_run_case_file(opt.case_file, opt.overrides);
    s.cfg = std::move(rc.cfg);
    s.settings = std::move(rc.settings);
    plan_and_check(opt, s);
    s.solver = make_solver(s.cfg);  // builds the particles: geometry errors surface here
  } catch (const CaseError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  s.source.text = read_file(opt.case_file);
  s.source.overrides = opt.overrides;
  s.dir = opt.out_dir ? std::filesystem::path(*opt.out_dir) : std::filesystem::path("runs") / s.cfg.name;
  return 0;
}

// Restart: the newest sound checkpoint of the run directory, and the case it came from.
int start_resumed(const RunOptions& opt, Start& s) {
  s.dir = *opt.restart;
  try {
    const Resume r = find_checkpoint(s.dir, [&](const std::string& why) { s.notes.push_back("refused " + why); });
    s.source = r.checkpoint.source;
    RunCase rc = read_run_case_text(s.source.text, (s.dir / "case.yaml").string(), s.source.overrides);
    s.cfg = std::move(rc.cfg);
    s.settings = std::move(rc.settings);
    plan_and_check(opt, s);
    s.solver = make_solver(s.cfg);
    s.solver->restore_state(r.checkpoint.state);
    s.resume_time = s.solver->time();
    s.notes.push_back("resuming from " + r.file.string() + " (step " + std::to_string(s.solver->step_count()) +
                      ", t = " + fmt(s.solver->time()) + " s)");
  } catch (const std::exception& e) {
    for (const auto& n : s.notes) std::cerr << n << '\n';
    std::cerr << "error: --restart " << s.dir.string() << ": " << e.what() << '\n';
    return 2;
  }
  return 0;
}

}  // namespace

int run_case(const RunOptions& opt) {
  if (opt.threads > 0) set_threads(opt.threads);
  Start st;
  if (const int rc = opt.restart ? start_resumed(opt, st) : start_fresh(opt, st); rc != 0) return rc;
  const CaseConfig& cfg = st.cfg;
  const AppSettings& settings = st.settings;
  Solver& solver = *st.solver;

  const InsituPlan& insitu_plan = st.insitu_plan;  // made with the estimate, before any output
  try {
    if (!opt.restart) {
      prepare_run_directory(st.dir, opt.force);
      write_run_case(st.dir, st.source);
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  const std::filesystem::path& dir = st.dir;

  RunLog log;
  try {
    log.open(dir / "log.txt", opt.restart.has_value());
    log.line("debrisflow " DEBRISFLOW_VERSION ": case " + cfg.name + " (" +
             (opt.restart ? (dir / "case.yaml").string() : opt.case_file) + "), " + std::to_string(cfg.dimension) +
             "-D, " + std::to_string(max_threads()) + " thread(s)");
    for (const auto& note : st.notes) log.line("  " + note);
    if (!opt.restart)
      for (const auto& note : solver.setup_notes()) log.note(note);
    log.line("  run directory: " + dir.string());

    VirtualDisplay display;  // outlives the driver and its Catalyst sink
    Driver driver(solver);
    const Trigger every = Trigger::every_time(cfg.time.output_interval);
    std::filesystem::path pvd;
    if (settings.output.vtk) {
      auto w = std::make_unique<vtk::VtpSeriesWriter>(dir, st.resume_time);
      pvd = w->index_path();
      driver.add_sink(std::move(w), every);
    }
    const Trigger diagnostics_every =
        Trigger::every_time(cfg.diagnostics.interval > 0 ? cfg.diagnostics.interval : cfg.time.output_interval);
    if (settings.output.diagnostics)
      driver.add_sink(std::make_unique<csv::DiagnosticsCsv>(dir / "diagnostics.csv", st.resume_time),
                      diagnostics_every);
    InsituRun insitu = start_insitu(
        insitu_plan, settings.insitu, dir, display, [&](const std::string& w) { log.error(w); },
        [&](const std::string& d) { log.file_only(d); });
    if (display.running()) log.line("  started Xvfb on display " + display.display() + " for rendering");
    if (insitu.sink) {
      log.line("  in situ: " + std::to_string(insitu_plan.scripts.size()) + " pipeline(s) -> " +
               (dir / settings.insitu.output).string());
      driver.add_sink(std::move(insitu.sink), insitu_plan.trigger);
    }
    // checkpoints: as the case asks, and always at the end or a stop
    Trigger ckpt_every;
    ckpt_every.steps = settings.checkpoint.every_steps;
    ckpt_every.wall_seconds = settings.checkpoint.every_seconds;
    auto ckpt =
        std::make_unique<checkpoint::CheckpointSink>(dir / "checkpoints", st.source, settings.checkpoint.keep,
                                                     [&](const std::string& f) { log.file_only("checkpoint " + f); });
    const checkpoint::CheckpointSink* checkpoints = ckpt.get();
    driver.add_sink(std::move(ckpt), ckpt_every, true);

    Progress progress(log, opt.quiet);
    driver.add_observer(&progress);
    RunStats stats(cfg.numerics.integrator == Integrator::Verlet);
    driver.add_observer(&stats);
    driver.set_stop_flag(&install_stop_handlers());

    if (st.resume_time && solver.time() >= cfg.time.end) {
      log.line("nothing to do: the run reached time.end = " + fmt(cfg.time.end) + " s");
      return 0;
    }
    const RunOutcome outcome = driver.run(st.resume_time.has_value());

    if (outcome == RunOutcome::Guarded) {
      const std::filesystem::path state = dir / "guard_state.vtp";
      vtk::write_vtp(solver.view(), state);
      log.error("error: " + driver.guard_message());
      log.error("  the offending state: " + state.string() + "; the last checkpoint is kept: " +
                (checkpoints->last().empty() ? std::string("none was written") : checkpoints->last().string()));
      for (const auto& line : stats.summary()) log.error("  " + line);
      return 3;
    }
    const double wall = progress.wall_seconds();
    const double steps = static_cast<double>(solver.step_count());
    const double n = static_cast<double>(solver.particle_count());
    if (outcome == RunOutcome::Stopped) {
      const int sig = stop_signal();
      log.error("stopped by " + std::string(sig == SIGINT ? "SIGINT" : "SIGTERM") + " at t = " + fmt(solver.time()) +
                " s (step " + fmt(steps, 12) + "); checkpoint " + checkpoints->last().string() +
                "; resume with: debrisflow run --restart " + dir.string());
      return 128 + sig;
    }
    log.line("done: t = " + fmt(solver.time()) + " s, " + fmt(steps, 10) + " steps, " + fmt(n, 10) +
             " particles, wall " + fmt(wall) + " s, " + fmt(n * steps / std::max(wall, 1e-9)) + " particle-steps/s, " +
             std::to_string(solver.removed_count()) + " particles left the domain");
    for (const auto& line : stats.summary()) log.line("  " + line);
    log.line("  peak memory " + fmt(peak_resident_memory() / 1048576.0, 5) + " MiB (estimated " +
             fmt((st.estimate.peak_bytes() + st.start_rss) / 1048576.0, 5) + " MiB)");
    if (insitu.seconds)
      log.line("  in situ: " + std::to_string(insitu.calls()) + " calls, " + fmt(insitu.seconds()) + " s, " +
               fmt(100 * insitu.seconds() / std::max(wall, 1e-9), 3) + " % of the wall time; images and extracts in " +
               (dir / settings.insitu.output).string());
    if (insitu.end_notes) {
      for (const auto& note : insitu.end_notes()) log.note(note);
      if (!insitu.end_notes().empty())
        log.line("  in situ at the end (movies, summary): " + fmt(insitu.end_seconds()) + " s");
    }
    if (!pvd.empty()) log.line("  particles: " + pvd.string() + " (open in ParaView)");
    if (settings.output.diagnostics) log.line("  diagnostics: " + (dir / "diagnostics.csv").string());
  } catch (const std::exception& e) {
    log.error("error: " + std::string(e.what()));
    return 1;
  }
  return 0;
}

}  // namespace df::app
