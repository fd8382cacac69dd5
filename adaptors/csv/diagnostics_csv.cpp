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

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',')
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

}  // namespace

DiagnosticsCsv::DiagnosticsCsv(std::filesystem::path file, std::optional<double> resume_time) : path_(std::move(file)) {
  std::vector<std::string> kept;
  if (resume_time) kept = rows_until(path_, *resume_time);
  out_.open(path_);
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
  for (const auto& line : kept) out_ << line << '\n';
  out_.flush();
  header_ = !kept.empty();
  kept_ = std::move(kept);
  out_ << std::setprecision(10);
}

// The kept rows under `header`, each cell under the column of its name in the file's
// header (the first of that name), empty where the file had none.
void DiagnosticsCsv::rewrite_kept(const std::string& header) {
  const std::vector<std::string> old = split(kept_.front()), now = split(header);
  std::vector<std::size_t> from(now.size(), old.size());  // old.size(): no such column
  for (std::size_t c = 0; c < now.size(); ++c)
    for (std::size_t k = 0; k < old.size() && from[c] == old.size(); ++k)
      if (old[k] == now[c]) from[c] = k;
  out_.close();
  out_.open(path_, std::ios::trunc);
  out_ << header << '\n';
  for (std::size_t r = 1; r < kept_.size(); ++r) {
    const std::vector<std::string> cells = split(kept_[r]);
    for (std::size_t c = 0; c < now.size(); ++c) {
      if (c) out_ << ',';
      if (from[c] < cells.size()) out_ << cells[from[c]];
    }
    out_ << '\n';
  }
  out_ << std::setprecision(10);
}

void DiagnosticsCsv::write(const StateView& s) {
  if (!header_ || !kept_.empty()) {  // the first row: the header, and a restart's rows under it
    std::string header = "time,step,dt";
    for (const auto& n : s.diagnostics.names) header += ',' + n;
    if (!kept_.empty() && kept_.front() != header)
      rewrite_kept(header);  // other columns than the file's
    else if (!header_)
      out_ << header << '\n';
    kept_.clear();
    header_ = true;
  }
  out_ << s.time << ',' << s.step << ',' << s.dt;
  for (Real v : s.diagnostics.values) out_ << ',' << v;
  out_ << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("could not write " + path_.string());
}

}  // namespace df::csv
