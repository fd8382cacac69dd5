// Command-line parsing for `debrisflow`. No side effects: parse() returns what was
// asked or throws UsageError with a one-line message.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace df::app {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Command { Help, Version, Run };

struct RunOptions {
  std::string case_file;
  std::optional<std::string> restart;  // --restart RUN_DIR: resume from its newest valid checkpoint
  std::optional<std::string> out_dir;  // default runs/<case name>
  int threads = 0;                     // 0 = OpenMP's default
  std::vector<std::string> overrides;  // --set key=value
  std::vector<std::string> catalyst_scripts;
  bool force = false;
  bool quiet = false;
  std::optional<double> max_memory;  // --max-memory: bytes the run may use (else MemAvailable)
};

struct Invocation {
  Command command = Command::Help;
  RunOptions run;
};

Invocation parse(const std::vector<std::string>& args);

// "8G", "512M", "1.5GiB", "300000" (bytes) -> bytes; throws UsageError naming the text.
double parse_size(const std::string& text);

std::string help_text();

}  // namespace df::app
