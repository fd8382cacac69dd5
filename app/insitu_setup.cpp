#include "insitu_setup.hpp"

#ifdef DEBRISFLOW_WITH_CATALYST
#include "catalyst/insitu_sink.hpp"

#include <dlfcn.h>
#endif

#include <stdexcept>

namespace df::app {

InsituPlan plan_insitu([[maybe_unused]] const CaseConfig& cfg, const InsituConfig& insitu, const RunOptions& opt) {
  InsituPlan plan;
  std::vector<std::string> names = insitu.pipelines;
  names.insert(names.end(), opt.catalyst_scripts.begin(), opt.catalyst_scripts.end());
  if (names.empty()) return plan;
#ifdef DEBRISFLOW_WITH_CATALYST
  const std::filesystem::path base = std::filesystem::path(cfg.source).parent_path();
  for (const auto& n : names) {
    try {
      const catalyst::Pipeline p = catalyst::resolve_pipeline(n, DEBRISFLOW_PIPELINES_DIR, base);
      plan.scripts.push_back(p.script.string());
      const catalyst::Rendering r = catalyst::rendering(p);
      plan.views += r == catalyst::Rendering::views ? 1 : 0;
      plan.images += r == catalyst::Rendering::images ? 1 : 0;
    } catch (const catalyst::InsituError& e) {
      throw std::runtime_error(e.what());
    }
  }
  if (plan.needs_display() && !display_available() && insitu.start_xvfb) require_xvfb();
  plan.trigger = insitu.every_steps > 0
                     ? Trigger::every_steps(insitu.every_steps)
                     : Trigger::every_time(insitu.every > 0 ? insitu.every : cfg.time.output_interval);
  return plan;
#else
  throw std::runtime_error("in-situ pipelines requested (" + names.front() +
                           ") but this debrisflow was built without the Catalyst adaptor "
                           "(configure with -DDEBRISFLOW_WITH_CATALYST=ON)");
#endif
}

double insitu_memory_estimate(const InsituPlan& plan, const InsituConfig& insitu) {
  if (plan.empty()) return 0;
  constexpr double kMiB = 1024.0 * 1024.0;
  return 300 * kMiB + (insitu.summary ? 45 * kMiB : 0) + 2 * kMiB * plan.images +
         (plan.needs_display() ? 190 * kMiB + 40 * kMiB * (plan.views - 1) : 0);
}

#ifdef DEBRISFLOW_WITH_CATALYST
namespace {

// The Catalyst module: next to the executable (build tree), or in ../lib/debrisflow
// (installed); loaded once and kept for the life of the process (ParaView does not
// unload cleanly). RTLD_GLOBAL: the Python extension modules ParaView imports need
// libpython's symbols, which the module brings.
catalyst::MakeSink load_catalyst_module() {
  static catalyst::MakeSink make = nullptr;
  if (make) return make;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::vector<std::filesystem::path> candidates;
  if (!ec) {
    candidates.push_back(exe.parent_path() / catalyst::kModuleName);
    candidates.push_back(exe.parent_path().parent_path() / "lib" / "debrisflow" / catalyst::kModuleName);
  }
  std::string why = "not found next to the executable or in ../lib/debrisflow";
  for (const auto& c : candidates) {
    if (!std::filesystem::exists(c, ec)) continue;
    void* handle = dlopen(c.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!handle) {
      why = dlerror();
      break;
    }
    make = reinterpret_cast<catalyst::MakeSink>(dlsym(handle, catalyst::kMakeSinkSymbol));
    if (!make) why = c.string() + " has no " + catalyst::kMakeSinkSymbol;
    break;
  }
  if (!make)
    throw std::runtime_error(std::string("cannot load the Catalyst adaptor ") + catalyst::kModuleName + ": " + why);
  return make;
}

}  // namespace
#endif

InsituRun start_insitu(const InsituPlan& plan, const InsituConfig& insitu, const std::filesystem::path& run_dir,
                       VirtualDisplay& display, std::function<void(const std::string&)> warn,
                       std::function<void(const std::string&)> detail) {
  InsituRun run;
  if (plan.empty()) return run;
#ifdef DEBRISFLOW_WITH_CATALYST
  if (plan.needs_display() && !display_available() && insitu.start_xvfb) display.start();
  catalyst::SinkArgs args;
  for (const auto& s : plan.scripts) {
    catalyst::Pipeline p;
    p.script = s;
    p.name = std::filesystem::path(s).stem().string();
    args.pipelines.push_back(p);
  }
  args.cfg = insitu;
  args.output_dir = run_dir / insitu.output;
  args.run_dir = run_dir;
  args.helper_dir = DEBRISFLOW_PIPELINES_DIR;
  args.warn = std::move(warn);
  args.detail = std::move(detail);
  std::unique_ptr<catalyst::InsituSink> sink(load_catalyst_module()(args));
  catalyst::InsituSink* raw = sink.get();
  run.seconds = [raw] { return raw->seconds(); };
  run.calls = [raw] { return raw->calls(); };
  run.end_seconds = [raw] { return raw->end_seconds(); };
  run.end_notes = [raw] { return raw->end_notes(); };
  run.sink = std::move(sink);
#else
  (void)display;
  (void)insitu;
  (void)run_dir;
  (void)warn;
  (void)detail;
#endif
  return run;
}

}  // namespace df::app
