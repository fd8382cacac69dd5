#include "insitu_setup.hpp"

#ifdef DEBRISFLOW_WITH_CATALYST
#include "catalyst/catalyst_sink.hpp"
#endif

#include <stdexcept>

namespace df::app {

InsituPlan plan_insitu(const CaseConfig& cfg, const RunOptions& opt) {
  InsituPlan plan;
  std::vector<std::string> names = cfg.insitu.pipelines;
  names.insert(names.end(), opt.catalyst_scripts.begin(), opt.catalyst_scripts.end());
  if (names.empty()) return plan;
#ifdef DEBRISFLOW_WITH_CATALYST
  const std::filesystem::path base = std::filesystem::path(cfg.source).parent_path();
  for (const auto& n : names) {
    try {
      const catalyst::Pipeline p = catalyst::resolve_pipeline(n, DEBRISFLOW_PIPELINES_DIR, base);
      plan.scripts.push_back(p.script.string());
      plan.renders = plan.renders || catalyst::renders(p);
    } catch (const catalyst::InsituError& e) {
      throw std::runtime_error(e.what());
    }
  }
  plan.trigger = cfg.insitu.every_steps > 0 ? Trigger::every_steps(cfg.insitu.every_steps)
                                            : Trigger::every_time(cfg.insitu.every > 0 ? cfg.insitu.every
                                                                                       : cfg.time.output_interval);
  return plan;
#else
  throw std::runtime_error("in-situ pipelines requested (" + names.front() +
                           ") but this debrisflow was built without the Catalyst adaptor "
                           "(configure with -DDEBRISFLOW_WITH_CATALYST=ON)");
#endif
}

InsituRun start_insitu(const InsituPlan& plan, const CaseConfig& cfg, const std::filesystem::path& run_dir,
                       VirtualDisplay& display, std::function<void(const std::string&)> warn,
                       std::function<void(const std::string&)> detail) {
  InsituRun run;
  if (plan.empty()) return run;
#ifdef DEBRISFLOW_WITH_CATALYST
  if (plan.renders && !display_available() && cfg.insitu.start_xvfb) display.start();
  std::vector<catalyst::Pipeline> pipelines;
  for (const auto& s : plan.scripts) {
    catalyst::Pipeline p;
    p.script = s;
    p.name = std::filesystem::path(s).stem().string();
    pipelines.push_back(p);
  }
  auto sink = std::make_unique<catalyst::CatalystSink>(std::move(pipelines), cfg.insitu, run_dir / cfg.insitu.output,
                                                       run_dir, DEBRISFLOW_PIPELINES_DIR, std::move(warn), std::move(detail));
  catalyst::CatalystSink* raw = sink.get();
  run.seconds = [raw] { return raw->seconds(); };
  run.calls = [raw] { return raw->calls(); };
  run.end_seconds = [raw] { return raw->end_seconds(); };
  run.end_notes = [raw] { return raw->end_notes(); };
  run.sink = std::move(sink);
#else
  (void)display;
  (void)cfg;
  (void)run_dir;
  (void)warn;
  (void)detail;
#endif
  return run;
}

}  // namespace df::app
