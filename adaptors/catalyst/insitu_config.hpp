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
  std::string output = "insitu";    // folder in the run directory
  int particle_extract_every = 10;  // extracts.py writes particles every this many calls
  bool start_xvfb = true;           // start an X server for rendering when there is no DISPLAY
  // the side views: a window from window[0] m behind the front to window[1] m ahead,
  // heights drawn vertical_exaggeration times their scale
  std::array<Real, 2> window{20, 5};
  Real vertical_exaggeration = 4;
  int render_every = 1;  // images every this many calls; extracts every call
  // colour ranges, fixed over the run (m; -)
  std::array<Real, 2> erosion_range{-0.2, 0.2};
  std::array<Real, 2> lambda_range{0, 1};
  bool movie = true;       // at the end: <stem>.mp4 per image series (needs ffmpeg)
  bool summary = true;     // at the end: summary.png
  std::string gauge_data;  // measured series per gauge: a path with {x} for the gauge's x
};
}  // namespace df
