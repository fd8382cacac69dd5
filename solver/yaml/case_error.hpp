#pragma once

#include <stdexcept>
#include <string>

namespace df {

// A problem with the case: its message is one line that says what and where.
class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace df
