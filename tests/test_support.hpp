// Helpers shared by the tests: paths and small case builders.
#pragma once

#include "config/case_reader.hpp"

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace df::test {

inline std::string source_path(const std::string& rel) { return std::string(DEBRISFLOW_SOURCE_DIR) + "/" + rel; }
inline std::string data_path(const std::string& rel) { return std::string(DEBRISFLOW_TEST_DATA_DIR) + "/" + rel; }
inline std::string case_path(const std::string& rel) { return std::string(DEBRISFLOW_TEST_CASES_DIR) + "/" + rel; }

inline CaseConfig load_case(const std::string& path, const std::vector<std::string>& overrides = {}) {
  return read_case_file(path, overrides);
}

// A geometry entry holding `shape` (a BoxShape, TankShape, ... filled in by the test).
template <class S>
PrimitiveConfig entry(const S& shape, const std::string& where = "geometry[0]") {
  PrimitiveConfig p;
  p.where = where;
  p.shape = std::make_shared<S>(shape);
  return p;
}

// The message of the CaseError that reading `text` throws, or "" if it reads fine.
inline std::string case_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    read_case_text(text, "test.yaml", overrides);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace df::test
