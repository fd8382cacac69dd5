// Output sink that runs ParaView Catalyst pipelines (Catalyst 2 style Python scripts,
// vtkCPPythonScriptV2Pipeline) on three channels:
//   particles    vtkPolyData, one vertex per particle, every particle field
//   bed          vtkImageData over the bed plane: initial and static bed heights,
//                erosion depth, entrained fraction
//   diagnostics  vtkTable, one row: time, step and the solver's diagnostics
// Nothing here depends on the window system: rendering pipelines need whatever the
// ParaView build needs (an X server for Debian's; none for OSMesa or EGL builds).
#pragma once

#include "config/case_config.hpp"
#include "run/driver.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace df::catalyst {

// A pipeline that cannot be loaded: the message names the script and the Python error.
class InsituError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Pipeline {
  std::string name;             // for messages, e.g. "erosion_depth"
  std::filesystem::path script; // absolute path
};

class CatalystSink final : public OutputSink {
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

  // Wall time spent in write() (s), and calls made.
  double seconds() const;
  std::size_t calls() const;
  // Wall time of end() (s), and its one-line notes (what it wrote, what it skipped and why).
  double end_seconds() const;
  std::vector<std::string> end_notes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The script of a pipeline named in the case or on the command line: a shipped name
// (pipelines/<name>.py), or a path (relative to `base`). Throws InsituError if missing.
Pipeline resolve_pipeline(const std::string& name_or_path, const std::filesystem::path& shipped_dir,
                          const std::filesystem::path& base);

// True if the script renders: creates a view, saves a screenshot or uses the helpers'
// SideView or write_png. Rendering pipelines run every insitu.render_every-th call.
bool renders(const Pipeline& p);

}  // namespace df::catalyst
