#include "config/case_reader.hpp"

#include "config/yaml_map.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace df {

namespace {

const std::vector<std::pair<std::string, ParticleKind>> kKinds = {
    {"boundary", ParticleKind::Boundary}, {"fluid", ParticleKind::Fluid}, {"sediment", ParticleKind::Sediment}};

void read_yield(YamlMap& mat, MaterialConfig& m) {
  std::optional<YamlMap> section = mat.optional_map("yield");
  if (!section) return;
  YamlMap& y = *section;
  m.yield = y.choice<YieldCriterion>("criterion", {{"none", YieldCriterion::None},
                                                   {"constant", YieldCriterion::Constant},
                                                   {"mohr_coulomb", YieldCriterion::MohrCoulomb},
                                                   {"drucker_prager", YieldCriterion::DruckerPrager}});
  const bool frictional = m.yield == YieldCriterion::MohrCoulomb || m.yield == YieldCriterion::DruckerPrager;
  if (m.yield == YieldCriterion::Constant) {
    m.tau_y = y.real("tau_y", std::nullopt, Range::non_negative());
  } else if (y.has("tau_y")) {
    y.fail("tau_y", "only used with criterion: constant (a frictional criterion computes it)");
  }
  if (frictional) {
    m.phi_deg = y.real("phi", std::nullopt, {0.0, 90.0, false, true});
    m.cohesion = y.real("cohesion", 0.0, Range::non_negative());
    if (m.yield == YieldCriterion::MohrCoulomb)
      m.pore_pressure_ratio = y.real("pore_pressure_ratio", 0.0, {0.0, 1.0, false, true});
    else if (y.has("pore_pressure_ratio"))
      y.fail("pore_pressure_ratio", "only used with mohr_coulomb (a bed's pore pressure comes from its sediment block)");
  } else {
    for (const char* k : {"phi", "cohesion"})
      if (y.has(k)) y.fail(k, "only used with criterion mohr_coulomb or drucker_prager");
  }
  y.finish();
}

void read_sediment(YamlMap& mat, MaterialConfig& m) {
  std::optional<YamlMap> section = mat.optional_map("sediment");
  if (!section) return;
  YamlMap& s = *section;
  SedimentConfig sc;
  sc.saturation = s.real("saturation", 0.0, Range::between(0, 1));
  sc.saturated_density = s.real("saturated_density", m.density, Range::positive());
  if (sc.saturated_density < m.density)
    s.fail("saturated_density", "must not be below the material's density " + std::to_string(m.density));
  sc.lambda_max = s.real("lambda_max", 0.9, {0.0, 1.0, false, true});
  sc.softening = s.choice<Softening>("softening", {{"with_debris", Softening::WithDebris}, {"yielding", Softening::Yielding}},
                                     Softening::WithDebris);
  if (auto found = s.optional_map("water")) {
    YamlMap& w = *found;
    sc.water_density = w.real("density", 1000.0, Range::positive());
    sc.water_sound_speed = w.real("sound_speed", 0.0, Range::non_negative());
    sc.water_gamma = w.real("gamma", 7.0, {1.0, std::nullopt, false, false});
    w.finish();
  }
  s.finish();
  m.sediment = sc;
}

MaterialConfig read_material(const std::string& name, const YAML::Node& node, const YamlSource& src,
                             const std::string& path, ViscosityModel visc) {
  YamlMap mat(node, path, src);
  MaterialConfig m;
  m.name = name;
  m.density = mat.real("density", std::nullopt, Range::positive());
  m.sound_speed = mat.real("sound_speed", 0.0, Range::non_negative());
  if (mat.has("sound_speed") && m.sound_speed == 0) mat.fail("sound_speed", "must be > 0 (or left out to choose it)");
  m.gamma = mat.real("gamma", 7.0, {1.0, std::nullopt, false, false});
  m.rheology = mat.choice<Rheology>("rheology", {{"newtonian", Rheology::Newtonian}, {"hbp", Rheology::HBP}},
                                    Rheology::Newtonian);
  const bool needs_nu = m.rheology == Rheology::HBP || visc == ViscosityModel::Laminar;
  if (needs_nu)
    m.nu = mat.real("viscosity", std::nullopt, Range::non_negative());
  else
    m.nu = mat.real("viscosity", 0.0, Range::non_negative());
  if (m.rheology == Rheology::HBP) {
    m.m = mat.real("m", 100.0, Range::positive());
    m.n = mat.real("n", 1.0, Range::positive());
    m.mu_max = mat.real("mu_max", 0.0, Range::non_negative());
    if (mat.has("mu_max") && m.mu_max == 0) mat.fail("mu_max", "must be > 0 (or left out for no cap)");
    read_yield(mat, m);
  } else {
    for (const char* k : {"m", "n", "mu_max", "yield"})
      if (mat.has(k)) mat.fail(k, "only used with rheology: hbp");
  }
  read_sediment(mat, m);
  mat.finish();
  return m;
}

Frame read_frame(YamlMap& prim, int dim) {
  Frame f;
  std::optional<YamlMap> section = prim.optional_map("frame");
  if (!section) return f;
  YamlMap& fr = *section;
  f.origin = fr.vector("origin", dim, Vec3{0, 0, 0});
  f.angle_deg = fr.real("angle", 0.0, Range::between(-90, 90));
  fr.finish();
  return f;
}

void read_box(YamlMap& shape, PrimitiveConfig& p, int dim) {
  p.min = shape.vector("min", dim);
  p.max = shape.vector("max", dim);
  for (int a = 0; a < dim; ++a)
    if (!(p.max[a] > p.min[a])) shape.fail("max", "must be greater than min along every axis");
}

PrimitiveConfig read_primitive(const YAML::Node& node, std::size_t index, const CaseConfig& c,
                               const YamlSource& src) {
  const std::string path = "geometry[" + std::to_string(index) + "]";
  YamlMap prim(node, path, src);
  PrimitiveConfig p;
  p.line = node.Mark().line + 1;
  p.where = src.file + ":" + std::to_string(p.line) + ": " + path;
  const int dim = c.dimension;

  static const char* const kShapes[] = {"box", "tank", "polygon", "channel", "wall", "flume"};
  std::vector<std::string> shapes;
  for (const char* s : kShapes)
    if (prim.has(s)) shapes.emplace_back(s);
  if (shapes.empty()) src.fail(node, path, "needs one shape: box, tank, polygon, channel, wall or flume");
  if (shapes.size() > 1) prim.fail(shapes[1], "conflicts with '" + shapes[0] + "': one shape per entry");
  const std::string shape_key = shapes[0];
  YamlMap shape = prim.map(shape_key);
  for (const char* s : kShapes) prim.child(s, false);

  const bool walls = shape_key == "tank" || shape_key == "channel" || shape_key == "wall" || shape_key == "flume";
  p.kind = prim.choice<ParticleKind>("kind", kKinds, walls ? std::optional(ParticleKind::Boundary) : std::nullopt);
  if (walls && p.kind != ParticleKind::Boundary) prim.fail("kind", "a " + shape_key + " is made of boundary particles");

  // keys that only matter in 3-D are read, and ignored, in 2-D: one case serves both
  const auto span = [&](const char* key, bool required) {
    if (!shape.has(key) && !required) {
      shape.child(key, false);
      return;
    }
    const auto w = shape.pair(key);
    if (!(w[1] > w[0])) shape.fail(key, "expected [y_min, y_max] with y_max > y_min");
    p.width_min = w[0];
    p.width_max = w[1];
  };

  if (shape_key == "box") {
    p.shape = Shape::Box;
    read_box(shape, p, dim);
  } else if (shape_key == "tank") {
    p.shape = Shape::Tank;
    read_box(shape, p, dim);
    p.layers = shape.integer("layers", 3, Range::between(1, 20));
    p.open_top = shape.boolean("open_top", true);
  } else if (shape_key == "polygon") {
    p.shape = Shape::Polygon;
    const YAML::Node v = shape.child("vertices");
    const std::string vp = shape.key_path("vertices");
    if (!v.IsSequence() || v.size() < 3) src.fail(v, vp, "expected a list of at least 3 [x, z] points");
    for (std::size_t k = 0; k < v.size(); ++k) {
      const std::string kp = vp + "[" + std::to_string(k) + "]";
      if (!v[k].IsSequence() || v[k].size() != 2) src.fail(v[k], kp, "expected a point [x, z]");
      p.vertices.push_back({yaml_real(v[k][0], kp, src), yaml_real(v[k][1], kp, src)});
    }
    span("width", dim == 3);
  } else if (shape_key == "channel") {
    p.shape = Shape::Channel;
    p.length = shape.real("length", std::nullopt, Range::positive());
    p.layers = shape.integer("layers", 3, Range::between(1, 20));
    const YAML::Node ends = shape.child("end_walls", false);
    if (ends) {
      const std::string ep = shape.key_path("end_walls");
      if (!ends.IsSequence() || ends.size() != 2) src.fail(ends, ep, "expected [upstream, downstream] booleans");
      try {
        p.end_wall_upstream = ends[0].as<bool>();
        p.end_wall_downstream = ends[1].as<bool>();
      } catch (const YAML::Exception&) {
        src.fail(ends, ep, "expected [upstream, downstream] booleans");
      }
    }
    const bool any_end = p.end_wall_upstream || p.end_wall_downstream;
    const Real width = shape.real("width", dim == 3 ? std::nullopt : std::optional<Real>(0.0), Range::positive());
    const Real height = shape.real("wall_height", dim == 3 || any_end ? std::nullopt : std::optional<Real>(0.0),
                                   Range::positive());
    p.width = dim == 3 ? width : 0.0;
    p.wall_height = dim == 3 || any_end ? height : 0.0;
  } else if (shape_key == "wall") {
    p.shape = Shape::Wall;
    p.from = shape.pair("from");
    p.to = shape.pair("to");
    if (std::hypot(p.to[0] - p.from[0], p.to[1] - p.from[1]) <= 0) shape.fail("to", "must differ from 'from'");
    p.layers = shape.integer("layers", 3, Range::between(1, 20));
    p.left = shape.choice<bool>("side", {{"left", true}, {"right", false}});
    span("width", dim == 3);
    if (auto found = shape.optional_map("gate")) {
      YamlMap& g = *found;
      GateConfig gate;
      gate.opening = g.choice<GateOpening>(
          "opening", {{"bottom_up", GateOpening::BottomUp}, {"centre_out", GateOpening::CentreOut}},
          GateOpening::BottomUp);
      const YAML::Node sch = g.child("schedule");
      const std::string sp = g.key_path("schedule");
      if (!sch.IsSequence() || sch.size() == 0) src.fail(sch, sp, "expected a list of [t, opened fraction] pairs");
      for (std::size_t k = 0; k < sch.size(); ++k) {
        const std::string kp = sp + "[" + std::to_string(k) + "]";
        if (!sch[k].IsSequence() || sch[k].size() != 2) src.fail(sch[k], kp, "expected [t, opened fraction]");
        const Real t = yaml_real(sch[k][0], kp, src), f = yaml_real(sch[k][1], kp, src);
        if (f < 0 || f > 1) src.fail(sch[k], kp, "the opened fraction must be in [0, 1]");
        if (!gate.schedule.empty() && (t <= gate.schedule.back()[0] || f < gate.schedule.back()[1]))
          src.fail(sch[k], kp, "times must increase and the opened fraction must not decrease");
        gate.schedule.push_back({t, f});
      }
      g.finish();
      p.gate = gate;
    }
  } else {
    p.shape = Shape::Flume;
    p.upstream = shape.real("upstream", 0.0);
    p.bend = shape.real("bend", std::nullopt);
    if (p.bend <= p.upstream) shape.fail("bend", "must lie downstream of 'upstream'");
    p.radius = shape.real("radius", std::nullopt, Range::positive());
    p.slope = shape.real("slope", std::nullopt, {0.0, 90.0, true, true});
    p.end_slope = shape.real("end_slope", std::nullopt, {-90.0, 90.0, true, true});
    if (p.end_slope > p.slope) shape.fail("end_slope", "the runout must be less steep than the slope");
    p.runout = shape.real("runout", std::nullopt, Range::non_negative());
    p.layers = shape.integer("layers", 3, Range::between(1, 20));
    const Real width = shape.real("width", dim == 3 ? std::nullopt : std::optional<Real>(0.0), Range::positive());
    const Real height = shape.real("wall_height", dim == 3 ? std::nullopt : std::optional<Real>(0.0), Range::positive());
    p.width = dim == 3 ? width : 0.0;
    p.wall_height = dim == 3 ? height : 0.0;
  }
  shape.finish();

  if (p.kind == ParticleKind::Boundary) {
    p.material = 0;
  }
  if (prim.has("material") || p.kind != ParticleKind::Boundary) {
    const std::string name = prim.text("material");
    int found = -1;
    for (std::size_t k = 0; k < c.materials.size(); ++k)
      if (c.materials[k].name == name) found = static_cast<int>(k);
    if (found < 0) prim.fail("material", "no material named '" + name + "' in materials");
    p.material = found;
  } else {
    prim.child("material", false);
  }
  p.frame = read_frame(prim, dim);
  p.velocity = prim.vector("velocity", dim, Vec3{0, 0, 0});
  p.pressure = prim.choice<InitialPressure>(
      "pressure", {{"hydrostatic", InitialPressure::Hydrostatic}, {"zero", InitialPressure::Zero}},
      InitialPressure::Hydrostatic);
  if (p.kind == ParticleKind::Boundary) {
    if (prim.has("velocity")) prim.fail("velocity", "boundary particles do not move");
  }
  prim.finish();
  return p;
}

void read_numerics(YamlMap& root, CaseConfig& c) {
  std::optional<YamlMap> section = root.optional_map("numerics");
  if (!section) return;
  YamlMap& n = *section;
  NumericsConfig& nc = c.numerics;
  nc.cfl = n.real("cfl", 0.2, {0.0, 1.0, true, false});
  nc.coefh = n.real("coefh", 1.0, {0.5, 3.0, false, false});
  if (auto found = n.optional_map("viscosity")) {
    YamlMap& v = *found;
    nc.viscosity = v.choice<ViscosityModel>(
        "model", {{"artificial", ViscosityModel::Artificial}, {"laminar", ViscosityModel::Laminar}});
    nc.alpha = v.real("alpha", nc.viscosity == ViscosityModel::Artificial ? 0.01 : 0.0, Range::non_negative());
    nc.viscous_operator = v.choice<ViscousOperator>(
        "operator", {{"morris", ViscousOperator::Morris}, {"stress_tensor", ViscousOperator::StressTensor}},
        ViscousOperator::Morris);
    v.finish();
  }
  if (auto found = n.optional_map("density_diffusion")) {
    YamlMap& d = *found;
    nc.diffusion = d.choice<DiffusionModel>("model", {{"none", DiffusionModel::None},
                                                      {"molteni", DiffusionModel::Molteni},
                                                      {"fourtakas", DiffusionModel::Fourtakas}});
    nc.delta = d.real("delta", 0.1, Range::between(0, 1));
    d.finish();
  }
  nc.boundary = n.choice<BoundaryModel>("boundary", {{"dynamic", BoundaryModel::Dynamic},
                                                    {"extrapolated", BoundaryModel::Extrapolated}},
                                        BoundaryModel::Dynamic);
  nc.expected_max_speed = n.real("expected_max_speed", 0.0, Range::non_negative());
  nc.sound_speed_factor = n.real("sound_speed_factor", 10.0, {1.0, std::nullopt, false, false});
  nc.integrator = n.choice<Integrator>("integrator", {{"verlet", Integrator::Verlet}, {"symplectic", Integrator::Symplectic}},
                                      Integrator::Verlet);
  if (nc.integrator == Integrator::Symplectic && n.has("verlet_steps"))
    n.fail("verlet_steps", "only used with integrator: verlet");
  nc.verlet_steps = n.integer("verlet_steps", 40, Range::between(1, 1000));
  nc.neighbour_skin = n.real("neighbour_skin", 0.15, Range::between(0, 1));
  nc.dt_max = n.real("dt_max", 0.0, Range::non_negative());
  nc.dt_fixed = n.real("dt_fixed", 0.0, Range::non_negative());
  n.finish();
}

void read_domain(YamlMap& root, CaseConfig& c) {
  std::optional<YamlMap> section = root.optional_map("domain");
  if (!section) return;
  YamlMap& d = *section;
  c.domain.given = true;
  c.domain.min = d.vector("min", c.dimension);
  c.domain.max = d.vector("max", c.dimension);
  for (int a = 0; a < c.dimension; ++a)
    if (!(c.domain.max[a] > c.domain.min[a])) d.fail("max", "must be greater than min along every axis");
  const YAML::Node per = d.child("periodic", false);
  if (per) {
    const std::string pp = d.key_path("periodic");
    if (!per.IsSequence() || static_cast<int>(per.size()) != c.dimension)
      d.source().fail(per, pp, "expected a list of " + std::to_string(c.dimension) + " booleans");
    for (int a = 0; a < c.dimension; ++a) {
      try {
        c.domain.periodic[static_cast<std::size_t>(a)] = per[a].as<bool>();
      } catch (const YAML::Exception&) {
        d.source().fail(per[a], pp, "expected true or false, got '" + per[a].Scalar() + "'");
      }
    }
  }
  d.finish();
}

CaseConfig parse(const YAML::Node& doc, const YamlSource& src) {
  YamlMap root(doc, "", src);
  CaseConfig c;
  c.source = src.file;
  c.name = root.text("name", std::filesystem::path(src.file).stem().string());
  root.text("description", std::string());
  c.dimension = root.integer("dimension");
  if (c.dimension != 2 && c.dimension != 3) root.fail("dimension", "must be 2 or 3 (got " + std::to_string(c.dimension) + ")");
  c.dp = root.real("dp", std::nullopt, Range::positive());
  c.gravity = root.vector("gravity", c.dimension,
                          c.dimension == 2 ? Vec3{0, -9.81, 0} : Vec3{0, 0, -9.81});
  read_domain(root, c);
  read_numerics(root, c);

  // materials: a map name -> properties, in file order
  const YAML::Node mats = root.child("materials");
  if (!mats.IsMap() || mats.size() == 0)
    src.fail(mats, "materials", "expected a map of material names to their properties");
  for (auto it = mats.begin(); it != mats.end(); ++it) {
    const std::string name = it->first.Scalar();
    c.materials.push_back(read_material(name, it->second, src, "materials." + name, c.numerics.viscosity));
  }
  if (c.materials.size() > 255) src.fail(mats, "materials", "at most 255 materials");

  const YAML::Node geo = root.child("geometry");
  if (!geo.IsSequence() || geo.size() == 0) src.fail(geo, "geometry", "expected a list of shapes");
  bool moving = false;
  for (std::size_t k = 0; k < geo.size(); ++k) {
    c.geometry.push_back(read_primitive(geo[k], k, c, src));
    moving = moving || c.geometry.back().kind != ParticleKind::Boundary;
  }
  if (!moving) src.fail(geo, "geometry", "has no fluid or sediment region: nothing would move");

  YamlMap time = root.map("time");
  c.time.end = time.real("end", std::nullopt, Range::positive());
  c.time.output_interval = time.real("output_interval", std::nullopt, Range::positive());
  time.finish();

  if (auto found = root.optional_map("phase_change")) {
    YamlMap& pc = *found;
    c.phase_change.enabled = pc.boolean("enabled", true);
    c.phase_change.yield_stress_ratio = pc.real("yield_stress_ratio", 0.8, {0.0, 1.0, true, false});
    c.phase_change.rest_speed = pc.real("rest_speed", 0.01, Range::non_negative());
    c.phase_change.rest_time = pc.real("rest_time", 0.05, Range::non_negative());
    pc.finish();
  }

  if (auto found = root.optional_map("diagnostics")) {
    YamlMap& d = *found;
    DiagnosticsConfig& dc = c.diagnostics;
    dc.interval = d.real("interval", 0.0, Range::non_negative());
    dc.front_min_neighbours = d.integer("front_min_neighbours", 3, Range::between(0, 1000));
    dc.bed_cell = d.real("bed_cell", 0.0, Range::non_negative());
    const YAML::Node g = d.child("gauges", false);
    if (g) {
      const std::string gp = d.key_path("gauges");
      if (!g.IsSequence()) src.fail(g, gp, "expected a list of x positions (m)");
      for (std::size_t k = 0; k < g.size(); ++k) dc.gauges.push_back(yaml_real(g[k], gp, src));
    }
    dc.gauge_width = d.real("gauge_width", 0.0, Range::non_negative());
    dc.centre_half_width = d.real("centre_half_width", 0.0, Range::non_negative());  // 3-D only
    dc.centre_y = d.real("centre_y", 0.0);
    d.finish();
  }

  if (auto found = root.optional_map("insitu")) {
    YamlMap& in = *found;
    InsituConfig& ic = c.insitu;
    const YAML::Node pl = in.child("pipelines");
    const std::string pp = in.key_path("pipelines");
    if (!pl.IsSequence() || pl.size() == 0) src.fail(pl, pp, "expected a list of pipeline names or script paths");
    for (std::size_t k = 0; k < pl.size(); ++k) {
      if (!pl[k].IsScalar()) src.fail(pl[k], pp, "expected a pipeline name or a script path");
      ic.pipelines.push_back(pl[k].Scalar());
    }
    if (in.has("every") && in.has("every_steps")) in.fail("every_steps", "conflicts with 'every': give one");
    ic.every = in.real("every", in.has("every_steps") ? 0.0 : c.time.output_interval, Range::non_negative());
    ic.every_steps = static_cast<std::uint64_t>(in.integer("every_steps", 0, Range::non_negative()));
    if (in.has("every") && ic.every == 0) in.fail("every", "must be > 0");
    if (in.has("every_steps") && ic.every_steps == 0) in.fail("every_steps", "must be > 0");
    const auto size = in.pair("image_size", std::array<Real, 2>{1280, 480});
    for (int a = 0; a < 2; ++a) {
      if (size[a] < 16 || size[a] > 8192 || size[a] != std::floor(size[a]))
        in.fail("image_size", "expected [width, height] in whole pixels, 16 to 8192");
      ic.image_size[static_cast<std::size_t>(a)] = static_cast<int>(size[a]);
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
    if (!ic.gauge_data.empty() && std::filesystem::path(ic.gauge_data).is_relative() && !c.source.empty())
      ic.gauge_data = (std::filesystem::path(c.source).parent_path() / ic.gauge_data).lexically_normal().string();
    in.finish();
  }

  if (auto found = root.optional_map("guard")) {
    YamlMap& g = *found;
    c.guard.enabled = g.boolean("enabled", true);
    c.guard.density_band = g.real("density_band", 0.5, {0.0, 10.0, true, false});
    c.guard.speed_factor = g.real("speed_factor", 10.0, {1.0, std::nullopt, false, false});
    g.finish();
  }

  if (auto found = root.optional_map("checkpoint")) {
    YamlMap& k = *found;
    c.checkpoint.every_steps = static_cast<std::uint64_t>(k.integer("every_steps", 0, Range::non_negative()));
    c.checkpoint.every_seconds = k.real("every_seconds", 0.0, Range::non_negative());
    c.checkpoint.keep = k.integer("keep", 3, Range::between(1, 1000));
    k.finish();
  }

  if (auto found = root.optional_map("output")) {
    YamlMap& o = *found;
    c.output.vtk = o.boolean("vtk", true);
    c.output.diagnostics = o.boolean("diagnostics", true);
    o.finish();
  }

  for (int a = 0; a < c.dimension; ++a)
    if (c.domain.periodic[static_cast<std::size_t>(a)] && !c.domain.given)
      root.fail("domain", "a periodic axis needs domain.min and domain.max");
  root.finish();
  return c;
}

// Applies "a.b.c=value" to the tree.
void apply_override(YAML::Node& root, const std::string& assignment, YamlSource& src) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw CaseError(src.file + ": --set " + assignment + ": expected key=value");
  const std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw CaseError(src.file + ": --set " + assignment + ": empty key in the path");
    parts.push_back(part);
  }
  YAML::Node value_node;
  try {
    value_node = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw CaseError(src.file + ": --set " + assignment + ": the value is not valid YAML (" + e.msg + ")");
  }
  YAML::Node cur = root;
  std::string walked;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    YAML::Node next;
    if (cur.IsSequence()) {
      std::size_t idx = 0;
      try {
        idx = std::stoul(parts[k]);
      } catch (const std::exception&) {
        throw CaseError(src.file + ": --set " + assignment + ": " + walked + " is a list: use an index");
      }
      if (idx >= cur.size()) throw CaseError(src.file + ": --set " + assignment + ": " + walked + " is out of range");
      next.reset(cur[idx]);
    } else {
      next.reset(cur[parts[k]]);
    }
    walked += (walked.empty() ? "" : ".") + parts[k];
    cur.reset(next);
  }
  if (cur.IsSequence()) {
    std::size_t idx = 0;
    try {
      idx = std::stoul(parts.back());
    } catch (const std::exception&) {
      throw CaseError(src.file + ": --set " + assignment + ": the parent is a list: use an index");
    }
    if (idx >= cur.size()) throw CaseError(src.file + ": --set " + assignment + ": index out of range");
    cur[idx] = value_node;
  } else {
    cur[parts.back()] = value_node;
  }
  // geometry[2] is written geometry.2 on the command line
  std::string display;
  for (const auto& part : parts) {
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    display += index ? "[" + part + "]" : (display.empty() ? "" : ".") + part;
  }
  src.overridden.insert(display);
}

CaseConfig load(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  YamlSource src;
  src.file = source;
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw CaseError(source + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw CaseError(source + ": malformed YAML: " + e.msg);
  }
  if (!doc || doc.IsNull()) throw CaseError(source + ": the file is empty");
  for (const auto& o : overrides) apply_override(doc, o, src);
  return parse(doc, src);
}

}  // namespace

CaseConfig read_case_text(const std::string& text, const std::string& source,
                          const std::vector<std::string>& overrides) {
  return load(text, source, overrides);
}

CaseConfig read_case_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw CaseError(path + ": no such case file");
  if (std::filesystem::is_directory(path, ec)) throw CaseError(path + ": is a directory, not a case file");
  std::ifstream in(path);
  if (!in) throw CaseError(path + ": cannot be read");
  std::stringstream buf;
  buf << in.rdbuf();
  return load(buf.str(), path, overrides);
}

}  // namespace df
