#include "config/material_reader.hpp"

#include "core/format.hpp"

#include <algorithm>

namespace df {

namespace {

// The yield laws a case can name (yield.criterion), each with its keys and its reader.
// A new law is one entry here.
struct YieldEntry {
  const char* criterion;
  std::vector<const char*> keys;
  YieldLaw (*read)(YamlMap& y);
};

const std::vector<YieldEntry>& yield_laws() {
  static const std::vector<YieldEntry> laws = {
      {"none", {}, [](YamlMap&) -> YieldLaw { return NoYield{}; }},
      {"constant",
       {"tau_y"},
       [](YamlMap& y) -> YieldLaw { return ConstantYield{y.real("tau_y", std::nullopt, Range::non_negative())}; }},
      {"mohr_coulomb",
       {"phi", "cohesion", "pore_pressure_ratio"},
       [](YamlMap& y) -> YieldLaw {
         const Real phi = y.real("phi", std::nullopt, Range::closed_open(0, 90));
         const Real c = y.real("cohesion", 0.0, Range::non_negative());
         return MohrCoulomb::make(phi, c, y.real("pore_pressure_ratio", 0.0, Range::closed_open(0, 1)));
       }},
      {"drucker_prager",
       {"phi", "cohesion"},
       [](YamlMap& y) -> YieldLaw {
         const Real phi = y.real("phi", std::nullopt, Range::closed_open(0, 90));
         return DruckerPrager::make(phi, y.real("cohesion", 0.0, Range::non_negative()));
       }},
  };
  return laws;
}

YieldLaw read_yield(YamlMap& mat) {
  std::optional<YamlMap> section = mat.optional_map("yield");
  if (!section) return NoYield{};
  YamlMap& y = *section;
  const auto& laws = yield_laws();
  std::vector<std::pair<std::string, std::size_t>> names;
  for (std::size_t k = 0; k < laws.size(); ++k) names.emplace_back(laws[k].criterion, k);
  const YieldEntry& law = laws[y.choice<std::size_t>("criterion", names)];
  const YieldLaw result = law.read(y);
  // a key of another criterion: say which criteria use it
  for (auto it = y.node().begin(); it != y.node().end(); ++it) {
    const std::string key = it->first.Scalar();
    std::string users;
    for (const auto& other : laws)
      for (const char* k : other.keys)
        if (key == k) users += (users.empty() ? "" : " or ") + std::string(other.criterion);
    if (!users.empty() && std::find(law.keys.begin(), law.keys.end(), key) == law.keys.end())
      y.fail(key, "only used with criterion: " + users);
  }
  y.finish();
  return result;
}

// pore_pressure: the debris's evolving pore pressure (rheology/pore_pressure.hpp), for a
// Mohr-Coulomb debris without a constant pore_pressure_ratio and without a sediment block.
void read_pore_pressure(YamlMap& mat, MaterialConfig& m) {
  std::optional<YamlMap> section = mat.optional_map("pore_pressure");
  if (!section) return;
  YamlMap& s = *section;
  const auto* mc = std::get_if<MohrCoulomb>(&m.yield);
  if (!mc) mat.fail("pore_pressure", "needs yield.criterion: mohr_coulomb (the pore pressure weakens its friction)");
  if (mc->pore_support > 0) mat.fail("pore_pressure", "replaces yield.pore_pressure_ratio: give one or the other");
  if (mat.has("sediment"))
    mat.fail("pore_pressure", "is for debris; a bed's pore pressure is its sediment block's (3.8)");
  PorePressureConfig c;
  c.solid_fraction = s.real("solid_fraction", c.solid_fraction, Range::between(0.3, 0.8));
  c.critical_solid_fraction = s.real("critical_solid_fraction", c.critical_solid_fraction, Range::between(0.3, 0.8));
  c.permeability = s.real("permeability", c.permeability, Range::positive());
  c.fluid_viscosity = s.real("fluid_viscosity", c.fluid_viscosity, Range::positive());
  c.fluid_density = s.real("fluid_density", c.fluid_density, Range::positive());
  if (c.fluid_density >= m.density)
    s.fail("fluid_density", "must be below the mixture's density " + format_number(m.density));
  c.grain_density = s.real("grain_density", c.grain_density, Range::positive());
  c.compressibility = s.real("compressibility", c.compressibility, Range::positive());
  c.reference_stress = s.real("reference_stress", c.reference_stress, Range::positive());
  c.grain_size = s.real("grain_size", c.grain_size, Range::positive());
  c.column = s.real("column", c.column, Range::positive());
  // beta in [0, 1], or `profile`: each column's own, from its velocity profile
  if (const YAML::Node beta = s.node()["segregation"]; beta && beta.IsScalar() && beta.Scalar() == "profile") {
    s.child("segregation");
    c.segregation_from_profile = true;
  } else if (beta && beta.IsScalar() && !YAML::convert<Real>::decode(beta, c.segregation)) {
    s.fail("segregation", "expected beta in [0, 1] or profile, got '" + beta.Scalar() + "'");
  } else {
    c.segregation = s.real("segregation", 0.0, Range::between(0, 1));
  }
  c.coarse_fraction = s.real("coarse_fraction", c.coarse_fraction, Range::open(0, 1));
  c.sorting_length = s.real("sorting_length", c.sorting_length, Range::non_negative());
  if (c.sorting_length > 0 && !c.segregates())
    s.fail("sorting_length", "only used with segregation (beta > 0 or profile)");
  c.coarse_permeability_decades =
      s.real("coarse_permeability_decades", c.coarse_permeability_decades, Range::non_negative());
  s.finish();
  m.pore_pressure = c;
}

void read_sediment(YamlMap& mat, MaterialConfig& m) {
  std::optional<YamlMap> section = mat.optional_map("sediment");
  if (!section) return;
  YamlMap& s = *section;
  SedimentConfig sc;
  sc.saturation = s.real("saturation", 0.0, Range::between(0, 1));
  sc.saturated_density = s.real("saturated_density", m.density, Range::positive());
  if (sc.saturated_density < m.density)
    s.fail("saturated_density", "must not be below the material's density " + format_number(m.density));
  sc.lambda_max = s.real("lambda_max", 0.9, Range::closed_open(0, 1));
  sc.softening = s.choice<Softening>(
      "softening", {{"with_debris", Softening::WithDebris}, {"yielding", Softening::Yielding}}, Softening::WithDebris);
  if (auto found = s.optional_map("water")) {
    YamlMap& w = *found;
    sc.water_density = w.real("density", 1000.0, Range::positive());
    sc.water_sound_speed = w.real("sound_speed", 0.0, Range::non_negative());
    sc.water_gamma = w.real("gamma", 7.0, Range::at_least(1));
    w.finish();
  }
  s.finish();
  m.sediment = sc;
}

}  // namespace

MaterialConfig read_material(const std::string& name, const YAML::Node& node, const YamlSource& src,
                             const std::string& path, ViscosityModel visc) {
  YamlMap mat(node, path, src);
  MaterialConfig m;
  m.name = name;
  m.density = mat.real("density", std::nullopt, Range::positive());
  m.sound_speed = mat.real("sound_speed", 0.0, Range::non_negative());
  if (mat.has("sound_speed") && m.sound_speed == 0) mat.fail("sound_speed", "must be > 0 (or left out to choose it)");
  m.gamma = mat.real("gamma", 7.0, Range::at_least(1));
  const bool hbp = mat.choice<bool>("rheology", {{"newtonian", false}, {"hbp", true}}, false);
  const bool needs_nu = hbp || visc == ViscosityModel::Laminar;
  if (needs_nu)
    m.nu = mat.real("viscosity", std::nullopt, Range::non_negative());
  else
    m.nu = mat.real("viscosity", 0.0, Range::non_negative());
  if (hbp) {
    HBP law;
    law.m = mat.real("m", 100.0, Range::positive());
    law.n = mat.real("n", 1.0, Range::positive());
    law.mu_max = mat.real("mu_max", 0.0, Range::non_negative());
    if (mat.has("mu_max") && law.mu_max == 0) mat.fail("mu_max", "must be > 0 (or left out for no cap)");
    m.flow = law;
    m.yield = read_yield(mat);
  } else {
    m.flow = Newtonian{};
    for (const char* k : {"m", "n", "mu_max", "yield"})
      if (mat.has(k)) mat.fail(k, "only used with rheology: hbp");
  }
  read_pore_pressure(mat, m);
  read_sediment(mat, m);
  mat.finish();
  return m;
}

}  // namespace df
