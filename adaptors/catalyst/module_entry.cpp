// The Catalyst module's one exported symbol (insitu_sink.hpp).
#include "catalyst/catalyst_sink.hpp"

extern "C" __attribute__((visibility("default"))) df::catalyst::InsituSink* debrisflow_make_catalyst_sink(
    const df::catalyst::SinkArgs& a) {
  return new df::catalyst::CatalystSink(a.pipelines, a.cfg, a.output_dir, a.run_dir, a.helper_dir, a.warn, a.detail);
}
