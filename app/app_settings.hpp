// The application's settings, read by the application from the case's document beside
// the physics (config/case_reader.hpp): in situ, checkpoints, output. The core's reader
// leaves these sections to this one, so the unknown-key check covers the whole file.
#pragma once

#include "catalyst/insitu_config.hpp"
#include "config/case_config.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace df::app {

using df::InsituConfig;

// Checkpoints of the full state, in <run>/checkpoints/.
struct CheckpointConfig {
  std::uint64_t every_steps = 0;  // 0: not by steps
  Real every_seconds = 0;         // wall-clock seconds; 0: not by time
  int keep = 3;                   // the newest this many are kept
};
struct OutputConfig {
  bool vtk = true;
  bool diagnostics = true;
};
struct AppSettings {
  InsituConfig insitu;
  CheckpointConfig checkpoint;
  OutputConfig output;
};

// A case as the command reads it: the physics and the application's settings.
struct RunCase {
  CaseConfig cfg;
  AppSettings settings;
};

// Reads and validates a case file or text (as read_case_file / read_case_text), with the
// application's sections. Throws CaseError.
RunCase read_run_case_file(const std::string& path, const std::vector<std::string>& overrides);
RunCase read_run_case_text(const std::string& text, const std::string& source,
                           const std::vector<std::string>& overrides);

}  // namespace df::app
