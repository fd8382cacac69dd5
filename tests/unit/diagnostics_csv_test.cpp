// diagnostics.csv across a restart (adaptors/csv): the rows up to the restart's time are
// kept, and where the run's columns differ from the file's (a binary with other
// diagnostics) they are rewritten under the run's header, by column name.
#include "csv/diagnostics_csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace df {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

StateView view(double t, std::vector<std::string> names, std::vector<Real> values) {
  StateView v;
  v.time = t;
  v.step = 7;
  v.dt = 0.5;
  v.diagnostics.names = std::move(names);
  v.diagnostics.values = std::move(values);
  return v;
}

TEST(DiagnosticsCsv, RestartKeepsTheRowsUpToItsTime) {
  const auto file = std::filesystem::temp_directory_path() / "df_csv_keep.csv";
  { std::ofstream(file) << "time,step,dt,a,b\n1,1,0.5,10,20\n2,2,0.5,11,21\n3,3,0.5,12,22\n"; }
  {
    csv::DiagnosticsCsv sink(file, 2.0);
    sink.write(view(2.5, {"a", "b"}, {13, 23}));
  }
  EXPECT_EQ(slurp(file), "time,step,dt,a,b\n1,1,0.5,10,20\n2,2,0.5,11,21\n2.5,7,0.5,13,23\n");
  std::filesystem::remove(file);
}

TEST(DiagnosticsCsv, RestartWithOtherColumnsRewritesTheKeptRowsByName) {
  const auto file = std::filesystem::temp_directory_path() / "df_csv_columns.csv";
  { std::ofstream(file) << "time,step,dt,a,b\n1,1,0.5,10,20\n2,2,0.5,11,21\n"; }
  {
    csv::DiagnosticsCsv sink(file, 2.0);
    sink.write(view(2.5, {"a", "held", "b"}, {13, 5, 23}));
  }
  EXPECT_EQ(slurp(file), "time,step,dt,a,held,b\n1,1,0.5,10,,20\n2,2,0.5,11,,21\n2.5,7,0.5,13,5,23\n");
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace df
