#include "restart.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace df::app {

checkpoint::CaseSource read_run_case(const std::filesystem::path& dir) {
  checkpoint::CaseSource s;
  std::ifstream in(dir / "case.yaml");
  if (!in)
    throw std::runtime_error((dir / "case.yaml").string() + ": missing (is " + dir.string() + " a run directory?)");
  std::stringstream text;
  text << in.rdbuf();
  s.text = text.str();
  std::ifstream over(dir / "overrides.txt");
  for (std::string line; std::getline(over, line);)
    if (!line.empty()) s.overrides.push_back(line);
  return s;
}

void write_run_case(const std::filesystem::path& dir, const checkpoint::CaseSource& s) {
  std::ofstream(dir / "case.yaml") << s.text;
  std::ofstream over(dir / "overrides.txt");
  for (const auto& o : s.overrides) over << o << '\n';
}

Resume find_checkpoint(const std::filesystem::path& dir, const std::function<void(const std::string&)>& refused) {
  const checkpoint::CaseSource here = read_run_case(dir);
  const auto files = checkpoint::list(dir / "checkpoints");
  if (files.empty()) throw std::runtime_error("no checkpoint in " + (dir / "checkpoints").string());
  for (const auto& f : files) {
    try {
      Resume r{checkpoint::read(f), f};
      if (r.checkpoint.source.fingerprint() != here.fingerprint())
        throw checkpoint::CheckpointError(f.string() + ": from a different case than " + (dir / "case.yaml").string());
      return r;
    } catch (const checkpoint::CheckpointError& e) {
      refused(std::string(e.what()) + "; trying the previous one");
    }
  }
  throw std::runtime_error("no usable checkpoint in " + (dir / "checkpoints").string());
}

}  // namespace df::app
