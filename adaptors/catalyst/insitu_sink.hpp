// The boundary between the command and the Catalyst module. ParaView's Catalyst and
// Python libraries add about 200 MB of resident memory and most of a second to a
// process that loads them, so they live in a module (libdebrisflow_catalyst.so) that
// the command loads with dlopen only when a run has pipelines. The module exports one
// C symbol, kMakeSinkSymbol, of type MakeSink. No VTK or ParaView here.
#pragma once

#include "catalyst/insitu_config.hpp"
#include "catalyst/pipeline_script.hpp"
#include "run/driver.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace df::catalyst {

// An output sink that runs pipelines and counts what they cost.
class InsituSink : public OutputSink {
 public:
  virtual double seconds() const = 0;      // wall time spent in write() (s)
  virtual std::size_t calls() const = 0;   // write() calls made
  virtual double end_seconds() const = 0;  // wall time of end() (movies, summary)
  // end()'s one-line notes: what it wrote, what it skipped and why ("warning: ..." lines
  // for what failed)
  virtual std::vector<std::string> end_notes() const = 0;
};

struct SinkArgs {
  std::vector<Pipeline> pipelines;
  InsituConfig cfg;
  std::filesystem::path output_dir;
  std::filesystem::path run_dir;                   // the solver's diagnostics.csv, for the summary
  std::filesystem::path helper_dir;                // pipelines' helper module
  std::function<void(const std::string&)> warn;    // one-line messages during the run
  std::function<void(const std::string&)> detail;  // full Python output, for the log file
};

// Returns a new sink (owned by the caller), or throws InsituError.
using MakeSink = InsituSink* (*)(const SinkArgs& args);
inline constexpr const char* kMakeSinkSymbol = "debrisflow_make_catalyst_sink";
inline constexpr const char* kModuleName = "libdebrisflow_catalyst.so";

}  // namespace df::catalyst
