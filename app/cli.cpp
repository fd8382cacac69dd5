#include "cli.hpp"

#include <cmath>

namespace df::app {

std::string help_text() {
  return R"(debrisflow - SPH-HBP-DP debris-flow solver with in-situ analysis

usage:
  debrisflow run CASE.yaml [options]   run a case
  debrisflow run --restart RUN_DIR     resume a run from its newest valid checkpoint
  debrisflow --help                    this text
  debrisflow --version                 the version

run options:
  --out DIR          run directory (default: runs/<case name>)
  --threads N        OpenMP threads (default: all cores, or OMP_NUM_THREADS)
  --set KEY=VALUE    override a case key before validation, e.g. --set dp=0.01,
                     --set numerics.cfl=0.1, --set geometry.1.velocity=[1,0];
                     repeatable
  --catalyst SCRIPT  add a Catalyst pipeline script (repeatable)
  --force            replace the results of an earlier run in DIR
  --quiet            no progress line
  --max-memory SIZE  refuse a case whose estimated peak memory exceeds SIZE (bytes,
                     or with K, M, G, T; default: MemAvailable of /proc/meminfo)
  --restart RUN_DIR  resume RUN_DIR from its newest valid checkpoint (with its case
                     and overrides; --threads may change, nothing else)

Checkpoints (every N steps or T seconds of wall time: checkpoint.every_steps,
checkpoint.every_seconds) go to RUN_DIR/checkpoints/, and always at the end and on
SIGINT or SIGTERM (the run then exits with 130 or 143 and says how to resume).

The run directory receives log.txt, case.yaml (the case as read), diagnostics.csv,
particles/*.vtp with particles.pvd (open it in ParaView), and the in-situ outputs.
Exit status: 0 done, 1 failed while running, 2 bad command line or case, 3 stopped
by the guard (a blow-up: its state is in RUN_DIR/guard_state.vtp), 130/143 stopped by
a signal.
Case keys are documented in docs/cases.md.
)";
}

double parse_size(const std::string& text) {
  const auto fail = [&]() -> double {
    throw UsageError("--max-memory needs a size such as 8G, 512M or 300000 (bytes), got '" + text + "'");
  };
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return fail();
  }
  std::string unit = text.substr(used);
  if (unit.size() > 1 && (unit.back() == 'B' || unit.back() == 'b')) unit.pop_back();  // 8GB, 8GiB
  if (unit.size() == 2 && (unit[1] == 'i' || unit[1] == 'I')) unit.pop_back();
  double scale = 1;
  if (unit.empty() || unit == "B" || unit == "b")
    scale = 1;
  else if (unit == "K" || unit == "k")
    scale = 1024.0;
  else if (unit == "M" || unit == "m")
    scale = 1024.0 * 1024;
  else if (unit == "G" || unit == "g")
    scale = 1024.0 * 1024 * 1024;
  else if (unit == "T" || unit == "t")
    scale = 1024.0 * 1024 * 1024 * 1024;
  else
    return fail();
  if (!(v > 0) || !std::isfinite(v)) return fail();
  return v * scale;
}

Invocation parse(const std::vector<std::string>& args) {
  Invocation inv;
  if (args.empty()) throw UsageError("no command given (try: debrisflow --help)");
  const std::string& first = args[0];
  if (first == "--help" || first == "-h" || first == "help") return inv;
  if (first == "--version" || first == "-V") {
    inv.command = Command::Version;
    return inv;
  }
  if (first != "run") throw UsageError("unknown command '" + first + "' (try: debrisflow --help)");
  inv.command = Command::Run;
  RunOptions& r = inv.run;
  auto value = [&](std::size_t& k, const std::string& opt) -> std::string {
    if (k + 1 >= args.size()) throw UsageError(opt + " needs a value");
    return args[++k];
  };
  for (std::size_t k = 1; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a == "--help" || a == "-h") {
      inv.command = Command::Help;
      return inv;
    } else if (a == "--out" || a == "-o") {
      r.out_dir = value(k, a);
    } else if (a == "--threads" || a == "-t") {
      const std::string v = value(k, a);
      std::size_t used = 0;
      int n = 0;
      try {
        n = std::stoi(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || n < 1) throw UsageError("--threads needs a positive integer, got '" + v + "'");
      r.threads = n;
    } else if (a == "--set" || a == "-s") {
      const std::string v = value(k, a);
      if (v.find('=') == std::string::npos || v.front() == '=')
        throw UsageError("--set needs KEY=VALUE, got '" + v + "'");
      r.overrides.push_back(v);
    } else if (a == "--catalyst") {
      r.catalyst_scripts.push_back(value(k, a));
    } else if (a == "--restart") {
      r.restart = value(k, a);
    } else if (a == "--max-memory") {
      r.max_memory = parse_size(value(k, a));
    } else if (a == "--force") {
      r.force = true;
    } else if (a == "--quiet" || a == "-q") {
      r.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + a + "' (try: debrisflow --help)");
    } else if (r.case_file.empty()) {
      r.case_file = a;
    } else {
      throw UsageError("unexpected argument '" + a + "' (one case file per run)");
    }
  }
  if (r.restart) {
    if (!r.case_file.empty()) throw UsageError("--restart resumes RUN_DIR with its own case: give no case file");
    if (!r.overrides.empty()) throw UsageError("--restart resumes the case as it was: --set cannot change it");
    if (r.out_dir) throw UsageError("--restart writes into RUN_DIR: --out does not apply");
    if (r.force) throw UsageError("--restart continues a run: --force does not apply");
    return inv;
  }
  if (r.case_file.empty()) throw UsageError("run needs a case file: debrisflow run CASE.yaml");
  return inv;
}

}  // namespace df::app
