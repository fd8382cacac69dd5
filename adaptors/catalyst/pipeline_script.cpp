#include "catalyst/pipeline_script.hpp"

#include <fstream>
#include <sstream>

namespace df::catalyst {

Pipeline resolve_pipeline(const std::string& name_or_path, const std::filesystem::path& shipped_dir,
                          const std::filesystem::path& base) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool bare = name_or_path.find('/') == std::string::npos && fs::path(name_or_path).extension() != ".py";
  fs::path script = bare ? shipped_dir / (name_or_path + ".py") : fs::path(name_or_path);
  if (!bare && script.is_relative()) {
    const fs::path rel = base / script;
    if (fs::exists(rel, ec)) script = rel;
  }
  if (!fs::is_regular_file(script, ec)) {
    if (bare)
      throw InsituError("pipeline '" + name_or_path + "': no such shipped pipeline (" + script.string() + ")");
    throw InsituError("pipeline " + name_or_path + ": no such script");
  }
  Pipeline p;
  p.script = fs::weakly_canonical(fs::absolute(script), ec);
  if (ec) p.script = fs::absolute(script).lexically_normal();
  p.name = p.script.stem().string();
  return p;
}

bool renders(const Pipeline& p) {
  std::ifstream in(p.script);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  return s.find("SaveScreenshot") != std::string::npos || s.find("CreateView") != std::string::npos ||
         s.find("Render(") != std::string::npos;
}

}  // namespace df::catalyst
