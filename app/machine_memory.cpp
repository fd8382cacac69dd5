#include "machine_memory.hpp"

#include "yaml/case_error.hpp"

#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>

namespace df::app {

namespace {

// The value of "Key:   1234 kB" in a /proc file, in bytes.
std::optional<double> proc_field(const char* file, const std::string& key) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ":", 0) != 0) continue;
    std::istringstream s(line.substr(key.size() + 1));
    double kb = 0;
    if (s >> kb) return kb * 1024.0;
  }
  return std::nullopt;
}

std::string count_text(double n) {
  std::ostringstream s;
  if (n < 1e9) {
    s << static_cast<std::uint64_t>(n);
  } else {
    s.precision(3);
    s << n;
  }
  return s.str();
}

}  // namespace

std::optional<double> available_memory() { return proc_field("/proc/meminfo", "MemAvailable"); }
double resident_memory() { return proc_field("/proc/self/status", "VmRSS").value_or(0); }
double peak_resident_memory() { return proc_field("/proc/self/status", "VmHWM").value_or(0); }

std::string describe(const RunEstimate& e) {
  std::ostringstream s;
  s << "estimate: " << count_text(e.particles()) << " particles (" << count_text(e.boundary) << " boundary, "
    << count_text(e.fluid) << " fluid, " << count_text(e.sediment) << " sediment), " << count_text(e.list_entries)
    << " neighbour-list entries; peak memory about " << format_bytes(resident_memory() + e.peak_bytes()) << " (fields "
    << format_bytes(e.fields) << ", lists " << format_bytes(e.lists) << ", set-up " << format_bytes(e.setup)
    << ", output " << format_bytes(e.output);
  if (e.insitu > 0) s << ", in situ " << format_bytes(e.insitu);
  s << ", the program " << format_bytes(resident_memory()) << ")";
  return s.str();
}

void check_memory(const CaseConfig& cfg, const RunEstimate& e, std::optional<double> max_memory) {
  std::ostringstream head;
  head << cfg.source << ": dp = " << cfg.dp << " m asks for " << count_text(e.particles()) << " particles ("
       << count_text(e.boundary) << " boundary, " << count_text(e.fluid) << " fluid, " << count_text(e.sediment)
       << " sediment)";
  if (e.particles() > static_cast<double>(std::numeric_limits<std::uint32_t>::max()))
    throw CaseError(head.str() + ", more than the 2^32 the solver can index; use a larger dp");
  const double rss = resident_memory();
  const double need = e.peak_bytes();
  // what the same run needs without the Verlet lists (cells: the same results, slower by
  // 5-15 %), or without the masks either (walk: 1.25-1.9 times slower in 3-D)
  const auto need_with = [&](NeighbourSearch search) {
    if (static_cast<int>(search) <= static_cast<int>(cfg.numerics.neighbour_search)) return need;
    CaseConfig other = cfg;
    other.numerics.neighbour_search = search;
    RunEstimate eo = estimate_run(other);
    eo.output = e.output;
    eo.insitu = e.insitu;
    return eo.peak_bytes();
  };
  const double need_cells = need_with(NeighbourSearch::Cells), need_walk = need_with(NeighbourSearch::Walk);
  const auto cells_hint = [&](double base, double limit) {
    if (need_cells < need && base + need_cells < limit)
      return ", numerics.neighbour_search: cells (about " + format_bytes(base + need_cells) + ")";
    if (need_walk < need && base + need_walk < limit)
      return ", numerics.neighbour_search: walk (about " + format_bytes(base + need_walk) + ")";
    return std::string();
  };
  if (max_memory) {
    if (rss + need > *max_memory)
      throw CaseError(head.str() + " and about " + format_bytes(rss + need) +
                      " of memory at peak, more than --max-memory " + format_bytes(*max_memory) +
                      "; use a larger dp" + cells_hint(rss, *max_memory) + " or raise --max-memory");
    return;
  }
  const std::optional<double> avail = available_memory();
  if (avail && need > *avail)
    throw CaseError(head.str() + " and about " + format_bytes(need) + " more memory at peak, more than the " +
                    format_bytes(*avail) + " available (MemAvailable); use a larger dp" + cells_hint(0, *avail) +
                    " or see --max-memory");
}

}  // namespace df::app
