// The in-situ settings of a run (the case's insitu section, read by the application:
// app/app_settings.cpp). No VTK or ParaView here.
#pragma once

#include "core/types.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace df {

// In-situ pipelines (adaptors/catalyst), run every `every` seconds simulated or every
// `every_steps` steps.
struct InsituConfig {
  std::vector<std::string> pipelines;  // shipped names (pipelines/<name>.py) or paths
  Real every = 0;
  std::uint64_t every_steps = 0;
  std::array<int, 2> image_size{1280, 480};
  std::string output = "insitu";       // folder in the run directory
  int particle_extract_every = 10;     // extracts.py writes particles every this many calls
  bool start_xvfb = true;              // start an X server for rendering when there is no DISPLAY
};
}  // namespace df
