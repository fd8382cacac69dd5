#include "app_settings.hpp"

#include "config/case_reader.hpp"
#include "yaml/document.hpp"
#include "yaml/yaml_map.hpp"

#include <cmath>
#include <filesystem>

namespace df::app {

namespace {

const std::vector<std::string> kSections = {"insitu", "checkpoint", "output"};

AppSettings read_settings(const YAML::Node& doc, const YamlSource& src, const CaseConfig& cfg) {
  YamlMap root(doc, "", src);
  AppSettings a;
  if (auto found = root.optional_map("insitu")) {
    YamlMap& in = *found;
    InsituConfig& ic = a.insitu;
    const YAML::Node pl = in.child("pipelines");
    const std::string pp = in.key_path("pipelines");
    if (!pl.IsSequence() || pl.size() == 0) src.fail(pl, pp, "expected a list of pipeline names or script paths");
    for (std::size_t k = 0; k < pl.size(); ++k) {
      if (!pl[k].IsScalar()) src.fail(pl[k], pp, "expected a pipeline name or a script path");
      ic.pipelines.push_back(pl[k].Scalar());
    }
    if (in.has("every") && in.has("every_steps")) in.fail("every_steps", "conflicts with 'every': give one");
    ic.every = in.real("every", in.has("every_steps") ? 0.0 : cfg.time.output_interval, Range::non_negative());
    ic.every_steps = static_cast<std::uint64_t>(in.integer("every_steps", 0, Range::non_negative()));
    if (in.has("every") && ic.every == 0) in.fail("every", "must be > 0");
    if (in.has("every_steps") && ic.every_steps == 0) in.fail("every_steps", "must be > 0");
    const auto size = in.pair("image_size", std::array<Real, 2>{1280, 480});
    for (std::size_t k = 0; k < 2; ++k) {  // the maps' layouts (titles, legends, axes) need 320 x 160
      const Real least = k == 0 ? 320 : 160;
      if (size[k] < least || size[k] > 8192 || size[k] != std::floor(size[k]))
        in.fail("image_size", "expected [width, height] in whole pixels, at least [320, 160], at most 8192");
      ic.image_size[k] = static_cast<int>(size[k]);
    }
    ic.output = in.text("output", std::string("insitu"));
    if (ic.output.empty() || ic.output.find("..") != std::string::npos || ic.output[0] == '/')
      in.fail("output", "expected a folder name inside the run directory");
    ic.particle_extract_every = in.integer("particle_extract_every", 10, Range::between(1, 1000000));
    ic.start_xvfb = in.boolean("start_xvfb", true);
    ic.window = in.pair("window", ic.window);
    if (ic.window[0] < 0 || ic.window[1] < 0 || ic.window[0] + ic.window[1] <= 0)
      in.fail("window", "expected [metres behind, metres ahead of the front], not negative, not both 0");
    ic.vertical_exaggeration = in.real("vertical_exaggeration", ic.vertical_exaggeration, Range::between(1, 100));
    ic.render_every = in.integer("render_every", 1, Range::between(1, 1000000));
    if (auto ranges = in.optional_map("ranges")) {
      for (auto [key, range] : {std::pair{"erosion_depth", &ic.erosion_range}, std::pair{"lambda", &ic.lambda_range}}) {
        *range = ranges->pair(key, *range);
        if (!((*range)[0] < (*range)[1])) ranges->fail(key, "expected [low, high] with low < high");
      }
      ranges->finish();
    }
    ic.movie = in.boolean("movie", true);
    ic.summary = in.boolean("summary", true);
    ic.gauge_data = in.text("gauge_data", std::string());
    if (!ic.gauge_data.empty() && std::filesystem::path(ic.gauge_data).is_relative() && !cfg.source.empty())
      ic.gauge_data = (std::filesystem::path(cfg.source).parent_path() / ic.gauge_data).lexically_normal().string();
    in.finish();
  }

  if (auto found = root.optional_map("checkpoint")) {
    YamlMap& k = *found;
    a.checkpoint.every_steps = static_cast<std::uint64_t>(k.integer("every_steps", 0, Range::non_negative()));
    a.checkpoint.every_seconds = k.real("every_seconds", 0.0, Range::non_negative());
    a.checkpoint.keep = k.integer("keep", 3, Range::between(1, 1000));
    k.finish();
  }

  if (auto found = root.optional_map("output")) {
    YamlMap& o = *found;
    a.output.vtk = o.boolean("vtk", true);
    a.output.diagnostics = o.boolean("diagnostics", true);
    o.finish();
  }
  return a;
}

RunCase read(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  YamlSource src;
  src.file = source;
  const YAML::Node doc = load_yaml_document(text, src, overrides);
  RunCase r;
  r.cfg = read_case(doc, src, kSections);
  r.settings = read_settings(doc, src, r.cfg);
  return r;
}

}  // namespace

RunCase read_run_case_file(const std::string& path, const std::vector<std::string>& overrides) {
  return read(read_document_file(path), path, overrides);
}

RunCase read_run_case_text(const std::string& text, const std::string& source,
                           const std::vector<std::string>& overrides) {
  return read(text, source, overrides);
}

}  // namespace df::app
