// The machine's memory as Linux reports it, and the check that refuses a case whose
// estimated peak does not fit, before any particle is made.
#pragma once

#include "config/case_config.hpp"
#include "setup/run_estimate.hpp"

#include <optional>
#include <string>

namespace df::app {

// MemAvailable of /proc/meminfo, in bytes; nothing when it cannot be read.
std::optional<double> available_memory();
// This process's resident set now (VmRSS) and at its peak so far (VmHWM), in bytes; 0
// when /proc/self/status cannot be read.
double resident_memory();
double peak_resident_memory();

// The header line: counts by kind, list entries, the peak and what holds it.
std::string describe(const RunEstimate& e);

// Throws CaseError with one line naming the case, dp and the figures when the run would
// index more particles than it can or need more memory than `max_memory` (bytes, the
// run's peak resident set) or, without it, than the machine has available.
void check_memory(const CaseConfig& cfg, const RunEstimate& e, std::optional<double> max_memory);

}  // namespace df::app
