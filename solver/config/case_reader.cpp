#include "config/case_reader.hpp"

#include "config/material_reader.hpp"
#include "core/format.hpp"
#include "yaml/document.hpp"
#include "yaml/yaml_map.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace df {

namespace {

const std::vector<std::pair<std::string, ParticleKind>> kKinds = {
    {"boundary", ParticleKind::Boundary}, {"fluid", ParticleKind::Fluid}, {"sediment", ParticleKind::Sediment}};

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

PrimitiveConfig read_primitive(const YAML::Node& node, std::size_t index, const CaseConfig& c, const YamlSource& src) {
  const std::string path = "geometry[" + std::to_string(index) + "]";
  YamlMap prim(node, path, src);
  PrimitiveConfig p;
  p.line = node.Mark().line + 1;
  p.where = src.file + ":" + std::to_string(p.line) + ": " + path;
  const int dim = c.dimension;

  const std::vector<ShapeEntry>& shapes = shape_registry();
  const ShapeEntry* entry = nullptr;
  std::string names;
  for (const ShapeEntry& e : shapes) {
    names += (names.empty() ? "" : ", ") + std::string(e.key);
    if (!prim.has(e.key)) continue;
    if (entry) prim.fail(e.key, "conflicts with '" + std::string(entry->key) + "': one shape per entry");
    entry = &e;
  }
  if (!entry) src.fail(node, path, "needs one shape: " + names);
  p.shape_key = entry->key;
  YamlMap shape = prim.map(entry->key);
  for (const ShapeEntry& e : shapes) prim.child(e.key, false);

  const bool walls = entry->role == ShapeRole::Wall;
  p.kind = prim.choice<ParticleKind>("kind", kKinds, walls ? std::optional(ParticleKind::Boundary) : std::nullopt);
  if (walls && p.kind != ParticleKind::Boundary)
    prim.fail("kind", "a " + p.shape_key + " is made of boundary particles");
  p.shape = entry->read(shape, {dim, c.walls.slip == WallSlip::Coulomb});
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
  nc.cfl = n.real("cfl", 0.2, Range::open_closed(0, 1));
  nc.coefh = n.real("coefh", 1.0, Range::between(0.5, 3));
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
  nc.boundary = n.choice<BoundaryModel>(
      "boundary", {{"dynamic", BoundaryModel::Dynamic}, {"extrapolated", BoundaryModel::Extrapolated}},
      BoundaryModel::Dynamic);
  nc.expected_max_speed = n.real("expected_max_speed", 0.0, Range::non_negative());
  nc.sound_speed_factor = n.real("sound_speed_factor", 10.0, Range::at_least(1));
  nc.integrator = n.choice<Integrator>(
      "integrator",
      {{"verlet", Integrator::Verlet}, {"symplectic", Integrator::Symplectic}, {"leapfrog", Integrator::Leapfrog}},
      Integrator::Verlet);
  if (nc.integrator != Integrator::Verlet && n.has("verlet_steps"))
    n.fail("verlet_steps", "only used with integrator: verlet");
  nc.verlet_steps = n.integer("verlet_steps", 40, Range::between(1, 1000));
  nc.rheology_update = n.choice<RheologyUpdate>(
      "rheology_update", {{"current", RheologyUpdate::Current}, {"lagged", RheologyUpdate::Lagged}},
      RheologyUpdate::Current);
  if (nc.rheology_update == RheologyUpdate::Lagged && nc.viscous_operator != ViscousOperator::Morris)
    n.fail("rheology_update", "lagged works with the Morris viscous operator only (viscosity.operator: morris)");
  nc.neighbour_skin = n.real("neighbour_skin", 0.15, Range::between(0, 1));
  nc.neighbour_search = n.choice<NeighbourSearch>(
      "neighbour_search", {{"lists", NeighbourSearch::Lists}, {"cells", NeighbourSearch::Cells}, {"walk", NeighbourSearch::Walk}},
      NeighbourSearch::Lists);
  nc.cell_subdivision = n.choice<int>("cell_size", {{"full", 1}, {"half", 2}},
                                      nc.neighbour_search == NeighbourSearch::Walk ? 2 : 1);
  nc.dt_max = n.real("dt_max", 0.0, Range::non_negative());
  nc.dt_fixed = n.real("dt_fixed", 0.0, Range::non_negative());
  n.finish();
}

void read_walls(YamlMap& root, CaseConfig& c) {
  std::optional<YamlMap> section = root.optional_map("walls");
  if (!section) return;
  YamlMap& w = *section;
  WallConfig& wc = c.walls;
  wc.impermeable = w.boolean("impermeable", true);
  wc.slip =
      w.choice<WallSlip>("slip", {{"no_slip", WallSlip::NoSlip}, {"coulomb", WallSlip::Coulomb}}, WallSlip::NoSlip);
  if (wc.slip == WallSlip::Coulomb) {
    wc.friction_angle = w.real("friction_angle", std::nullopt, Range::between(0, 89));
    wc.slip_speed = w.real("slip_speed", 0.01, Range::positive());
    wc.turbulence = w.real("turbulence", 0.0, Range::non_negative());
    wc.turbulence_column = w.real("turbulence_column", 0.0, Range::non_negative());
    if (wc.turbulence_column > 0 && wc.turbulence == 0)
      w.fail("turbulence_column", "only used with turbulence (Voellmy's xi) > 0");
    wc.bed_turbulence = w.boolean("bed_turbulence", true);
    if (w.has("bed_turbulence") && wc.turbulence == 0)
      w.fail("bed_turbulence", "only used with turbulence (Voellmy's xi) > 0");
    if (c.numerics.boundary != BoundaryModel::Extrapolated)
      w.fail("slip",
             "coulomb needs numerics.boundary: extrapolated (the friction's normal stress is the pressure "
             "the flow puts on the wall)");
  } else {
    for (const char* key : {"friction_angle", "slip_speed", "turbulence", "turbulence_column", "bed_turbulence"})
      if (w.has(key)) w.fail(key, "only used with slip: coulomb");
  }
  w.finish();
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

CaseConfig parse(const YAML::Node& doc, const YamlSource& src, const std::vector<std::string>& app_sections) {
  YamlMap root(doc, "", src);
  CaseConfig c;
  c.source = src.file;
  c.name = root.text("name", std::filesystem::path(src.file).stem().string());
  root.text("description", std::string());
  c.dimension = root.integer("dimension");
  if (c.dimension != 2 && c.dimension != 3)
    root.fail("dimension", "must be 2 or 3 (got " + std::to_string(c.dimension) + ")");
  c.dp = root.real("dp", std::nullopt, Range::positive());
  c.gravity = root.vector("gravity", c.dimension, c.dimension == 2 ? Vec3{0, -9.81, 0} : Vec3{0, 0, -9.81});
  read_domain(root, c);
  read_numerics(root, c);
  read_walls(root, c);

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
    c.phase_change.yield_stress_ratio = pc.real("yield_stress_ratio", 0.8, Range::open_closed(0, 1));
    c.phase_change.rest_speed = pc.real("rest_speed", 0.01, Range::non_negative());
    c.phase_change.rest_time = pc.real("rest_time", 0.05, Range::non_negative());
    c.phase_change.criterion = pc.choice<ErosionCriterion>(
        "criterion",
        {{"viscosity", ErosionCriterion::Viscosity}, {"stress", ErosionCriterion::Stress},
         {"rate", ErosionCriterion::Rate}},
        ErosionCriterion::Viscosity);
    const bool by_stress = c.phase_change.criterion != ErosionCriterion::Viscosity;
    if (by_stress && c.walls.slip != WallSlip::Coulomb)
      pc.fail("criterion", std::string(c.phase_change.criterion == ErosionCriterion::Stress ? "stress" : "rate") +
                               " needs walls.slip: coulomb (the shear the flow puts on the bed is the friction on "
                               "its surface)");
    if (by_stress) {
      c.phase_change.failure_time = pc.real("failure_time", 0.02, Range::non_negative());
    } else if (pc.has("failure_time")) {
      pc.fail("failure_time", "only used with criterion: stress or rate");
    }
    pc.finish();
  }

  if (auto found = root.optional_map("diagnostics")) {
    YamlMap& d = *found;
    DiagnosticsConfig& dc = c.diagnostics;
    dc.interval = d.real("interval", 0.0, Range::non_negative());
    dc.front_min_neighbours = d.integer("front_min_neighbours", 3, Range::between(0, 1000));
    dc.bed_cell = d.real("bed_cell", 0.0, Range::non_negative());
    // x positions of sections; each names its columns by x as format_number writes it
    // (h_32, volume_behind_0: diagnostics/flow_diagnostics.cpp), so no two may write alike
    const auto read_sections = [&](const char* key, std::vector<Real>& xs) {
      const YAML::Node g = d.child(key, false);
      if (!g) return;
      const std::string gp = d.key_path(key);
      if (!g.IsSequence()) src.fail(g, gp, "expected a list of x positions (m)");
      std::vector<std::string> names;
      for (std::size_t k = 0; k < g.size(); ++k) {
        const Real x = yaml_real(g[k], gp, src);
        std::string name = format_number(x);
        if (std::find(names.begin(), names.end(), name) != names.end())
          src.fail(g[k], gp, "x = " + name + " is listed twice (its columns would be written twice)");
        names.push_back(std::move(name));
        xs.push_back(x);
      }
    };
    read_sections("gauges", dc.gauges);
    read_sections("reaches", dc.reaches);
    dc.gauge_width = d.real("gauge_width", 0.0, Range::non_negative());
    dc.centre_half_width = d.real("centre_half_width", 0.0, Range::non_negative());  // 3-D only
    dc.centre_y = d.real("centre_y", 0.0);
    dc.front_depth = d.real("front_depth", 0.0, Range::non_negative());
    d.finish();
  }

  if (auto found = root.optional_map("guard")) {
    YamlMap& g = *found;
    c.guard.enabled = g.boolean("enabled", true);
    c.guard.density_band = g.real("density_band", 0.5, Range::open_closed(0, 10));
    c.guard.speed_factor = g.real("speed_factor", 10.0, Range::at_least(1));
    g.finish();
  }

  if (auto found = root.optional_map("perturbation")) {
    YamlMap& pm = *found;
    c.perturbation.amplitude = pm.real("amplitude", std::nullopt, Range::open_closed(0, 0.1));
    c.perturbation.seed = pm.integer("seed", std::nullopt, Range::between(0, 1000000000));
    pm.finish();
  }

  // the application's sections: its reader (app/app_settings.cpp) checks them
  for (const std::string& key : app_sections) root.child(key, false);

  for (int a = 0; a < c.dimension; ++a)
    if (c.domain.periodic[static_cast<std::size_t>(a)] && !c.domain.given)
      root.fail("domain", "a periodic axis needs domain.min and domain.max");
  root.finish();
  return c;
}

CaseConfig load(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  YamlSource src;
  src.file = source;
  const YAML::Node doc = load_yaml_document(text, src, overrides);
  return parse(doc, src, {});
}

}  // namespace

CaseConfig read_case(const YAML::Node& doc, const YamlSource& src, const std::vector<std::string>& app_sections) {
  return parse(doc, src, app_sections);
}

CaseConfig read_case_text(const std::string& text, const std::string& source,
                          const std::vector<std::string>& overrides) {
  return load(text, source, overrides);
}

CaseConfig read_case_file(const std::string& path, const std::vector<std::string>& overrides) {
  return load(read_document_file(path), path, overrides);
}

}  // namespace df
