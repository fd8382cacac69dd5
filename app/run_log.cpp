#include "run_log.hpp"

#include <iostream>

namespace df::app {

void RunLog::line(const std::string& text) {
  std::cout << text << '\n' << std::flush;
  file_only(text);
}

void RunLog::error(const std::string& text) {
  std::cout << std::flush;
  std::cerr << text << '\n' << std::flush;
  file_only(text);
}

void RunLog::note(const std::string& text) {
  if (text.rfind("warning:", 0) == 0)
    error("  " + text);
  else
    line("  " + text);
}

void RunLog::file_only(const std::string& text) {
  if (file_.is_open()) file_ << text << '\n' << std::flush;
}

}  // namespace df::app
