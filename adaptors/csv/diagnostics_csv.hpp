// Output sink: the solver's diagnostics, one CSV row per output time.
#pragma once

#include "run/driver.hpp"

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace df::csv {

class DiagnosticsCsv final : public OutputSink {
 public:
  // With `resume_time` (a restart), the rows up to that time are kept and continued; if
  // the run's columns differ from the file's (a restart by a binary with other
  // diagnostics), the kept rows are rewritten under the run's header, by column name,
  // empty where the file had no such column.
  explicit DiagnosticsCsv(std::filesystem::path file, std::optional<double> resume_time = std::nullopt);
  std::string name() const override { return "diagnostics"; }
  void write(const StateView& state) override;

 private:
  void rewrite_kept(const std::string& header);  // the kept rows under the run's header

  std::filesystem::path path_;
  std::ofstream out_;
  bool header_ = false;
  std::vector<std::string> kept_;  // a restart's kept header and rows, until the first write
};

}  // namespace df::csv
