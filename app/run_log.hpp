// Lines for the user: to standard output and to <run>/log.txt.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace df::app {

class RunLog {
 public:
  // `append`: a resumed run continues its log.
  void open(const std::filesystem::path& file, bool append = false) {
    file_.open(file, append ? std::ios::app : std::ios::trunc);
  }
  void line(const std::string& text);
  // To standard error and the file.
  void error(const std::string& text);
  // A note of set-up or in situ: an error() when it starts with "warning:", else a line().
  void note(const std::string& text);
  // Only to the file (progress lines already shown in place on a terminal).
  void file_only(const std::string& text);

 private:
  std::ofstream file_;
};

}  // namespace df::app
