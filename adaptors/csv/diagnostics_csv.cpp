#include "csv/diagnostics_csv.hpp"

#include <iomanip>
#include <stdexcept>
#include <string>
#include <vector>

namespace df::csv {

namespace {

// The header and the rows of `file` whose time is at most t.
std::vector<std::string> rows_until(const std::filesystem::path& file, double t) {
  std::vector<std::string> keep;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (keep.empty()) {
      keep.push_back(line);
      continue;
    }
    const double row_t = std::stod(line.substr(0, line.find(',')));
    if (row_t <= t * (1 + 1e-9) + 1e-12) keep.push_back(line);  // as printed: 10 significant digits
  }
  return keep;
}

}  // namespace

DiagnosticsCsv::DiagnosticsCsv(std::filesystem::path file, std::optional<double> resume_time) : path_(std::move(file)) {
  std::vector<std::string> kept;
  if (resume_time) kept = rows_until(path_, *resume_time);
  out_.open(path_);
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
  for (const auto& line : kept) out_ << line << '\n';
  header_ = !kept.empty();
  out_ << std::setprecision(10);
}

void DiagnosticsCsv::write(const StateView& s) {
  if (!header_) {
    out_ << "time,step,dt";
    for (const auto& n : s.diagnostics.names) out_ << ',' << n;
    out_ << '\n';
    header_ = true;
  }
  out_ << s.time << ',' << s.step << ',' << s.dt;
  for (Real v : s.diagnostics.values) out_ << ',' << v;
  out_ << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("could not write " + path_.string());
}

}  // namespace df::csv
