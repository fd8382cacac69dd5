// Output sink that runs ParaView Catalyst pipelines (Catalyst 2 style Python scripts,
// vtkCPPythonScriptV2Pipeline) on three channels:
//   particles    vtkPolyData, one vertex per particle, every particle field
//   bed          vtkImageData over the bed plane: initial and static bed heights,
//                erosion depth, entrained fraction
//   diagnostics  vtkTable, one row: time, step and the solver's diagnostics
// Nothing here depends on the window system: rendering pipelines need whatever the
// ParaView build needs (an X server for Debian's; none for OSMesa or EGL builds).
// Built into the loadable module libdebrisflow_catalyst.so (insitu_sink.hpp), so that
// ParaView is only loaded by runs that have pipelines.
#pragma once

#include "catalyst/insitu_sink.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace df::catalyst {

class CatalystSink final : public InsituSink {
 public:
  // `warn` receives one-line messages (a pipeline that failed during the run);
  // `detail` the full Python output of a failure, for the log file.
  // `run_dir` holds the solver's diagnostics.csv, which the end-of-run summary reads.
  CatalystSink(std::vector<Pipeline> pipelines, const InsituConfig& cfg, std::filesystem::path output_dir,
               std::filesystem::path run_dir, std::filesystem::path helper_dir,
               std::function<void(const std::string&)> warn, std::function<void(const std::string&)> detail);
  ~CatalystSink() override;

  std::string name() const override { return "catalyst"; }
  void begin(const StateView& state) override;
  void write(const StateView& state) override;
  // Writes <insitu>/bed_final.csv, then (insitu.movie, insitu.summary) assembles each
  // image series into a movie and draws summary.png (pipelines/debrisflow_finish.py).
  // Nothing here stops the run: what failed is said in end_notes().
  void end(const StateView& state) override;

  double seconds() const override;
  std::size_t calls() const override;
  double end_seconds() const override;
  std::vector<std::string> end_notes() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace df::catalyst
