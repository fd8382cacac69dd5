// Case files: a valid case reads into the struct with its defaults; each class of bad
// input is refused with a one-line message naming the file, the line and the key.
#include "app_settings.hpp"
#include "shapes/box.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <regex>

namespace df {
namespace {

const char* kValid = R"(name: tiny
dimension: 2
dp: 0.01
materials:
  water:
    density: 1000
geometry:
  - tank: {min: [0, 0], max: [0.2, 0.2]}
  - box: {min: [0, 0], max: [0.1, 0.1]}
    kind: fluid
    material: water
time:
  end: 0.1
  output_interval: 0.01
)";

std::string with(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

void expect_error(const std::string& text, const std::string& pattern, const std::vector<std::string>& o = {}) {
  const std::string msg = test::case_error(text, o);
  EXPECT_TRUE(std::regex_search(msg, std::regex(pattern))) << "message: '" << msg << "'\nexpected: " << pattern;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line";
}

TEST(CaseReader, ValidCaseAndDefaults) {
  const CaseConfig c = read_case_text(kValid, "tiny.yaml");
  EXPECT_EQ(c.name, "tiny");
  EXPECT_EQ(c.dimension, 2);
  EXPECT_DOUBLE_EQ(c.dp, 0.01);
  ASSERT_EQ(c.materials.size(), 1u);
  EXPECT_EQ(c.materials[0].name, "water");
  EXPECT_DOUBLE_EQ(c.materials[0].gamma, 7.0);
  EXPECT_TRUE(std::holds_alternative<Newtonian>(c.materials[0].flow));
  ASSERT_EQ(c.geometry.size(), 2u);
  EXPECT_EQ(c.geometry[0].shape_key, "tank");
  EXPECT_EQ(c.geometry[0].kind, ParticleKind::Boundary);
  EXPECT_EQ(c.geometry[0].shape_as<TankShape>().layers, 3);
  EXPECT_EQ(c.geometry[1].kind, ParticleKind::Fluid);
  EXPECT_DOUBLE_EQ(c.gravity[1], -9.81);
  EXPECT_DOUBLE_EQ(c.numerics.cfl, 0.2);
  EXPECT_EQ(c.numerics.viscosity, ViscosityModel::Artificial);
  EXPECT_DOUBLE_EQ(c.numerics.alpha, 0.01);
  EXPECT_EQ(c.numerics.diffusion, DiffusionModel::Fourtakas);
  EXPECT_EQ(c.numerics.verlet_steps, 40);
  EXPECT_EQ(c.numerics.rheology_update, RheologyUpdate::Current);
  EXPECT_FALSE(c.domain.given);
}

// One case file serves both dimensions: [x, y, z] loses y in 2-D, and keys that only
// matter in 3-D (widths) are read and ignored.
TEST(CaseReader, ThreeDimensionalVectorsInTwoDimensions) {
  const CaseConfig c = read_case_text(with("max: [0.1, 0.1]", "max: [0.1, 7.0, 0.1]"), "tiny.yaml");
  EXPECT_DOUBLE_EQ(c.geometry[1].shape_as<BoxShape>().max[0], 0.1);
  EXPECT_DOUBLE_EQ(c.geometry[1].shape_as<BoxShape>().max[1], 0.1);
  expect_error(with("max: [0.1, 0.1]", "max: [0.1, y, 0.1]"), R"(box\.max: expected a number, got 'y')");
  const CaseConfig w = read_case_text(with("  - box: {min: [0, 0], max: [0.1, 0.1]}",
                                           "  - polygon: {vertices: [[0, 0], [0.1, 0], [0, 0.1]], width: [-1, 1]}"),
                                      "tiny.yaml");
  EXPECT_EQ(w.geometry[1].shape_key, "polygon");
}

TEST(CaseReader, OverridesFromTheCommandLine) {
  const CaseConfig c =
      read_case_text(kValid, "tiny.yaml", {"dp=0.005", "numerics.cfl=0.1", "geometry.1.velocity=[1, 0]"});
  EXPECT_DOUBLE_EQ(c.dp, 0.005);
  EXPECT_DOUBLE_EQ(c.numerics.cfl, 0.1);
  EXPECT_DOUBLE_EQ(c.geometry[1].velocity[0], 1.0);
  expect_error(kValid, R"(numerics\.cfl \(set on the command line\): must be > 0)", {"numerics.cfl=-1"});
  expect_error(kValid, R"(--set dp: expected key=value)", {"dp"});
  EXPECT_EQ(read_case_text(kValid, "tiny.yaml", {"numerics.neighbour_search=cells"}).numerics.neighbour_search,
            NeighbourSearch::Cells);
  const CaseConfig walk = read_case_text(kValid, "tiny.yaml", {"numerics.neighbour_search=walk"});
  EXPECT_EQ(walk.numerics.neighbour_search, NeighbourSearch::Walk);
  EXPECT_EQ(walk.numerics.cell_subdivision, 2);  // the walk's half cells
  EXPECT_EQ(read_case_text(kValid, "tiny.yaml").numerics.cell_subdivision, 1);
  EXPECT_EQ(read_case_text(kValid, "tiny.yaml", {"numerics.neighbour_search=walk", "numerics.cell_size=full"})
                .numerics.cell_subdivision,
            1);
  expect_error(kValid, R"(numerics\.cell_size.*unknown choice 'quarter')", {"numerics.cell_size=quarter"});
  EXPECT_EQ(read_case_text(kValid, "tiny.yaml").numerics.neighbour_search, NeighbourSearch::Lists);
  expect_error(kValid, R"(numerics\.neighbour_search.*unknown choice 'verlet' \(expected one of: )",
               {"numerics.neighbour_search=verlet"});
  expect_error(kValid, R"(geometry is a list: use an index)", {"geometry.x.kind=fluid"});
  const CaseConfig reaches = read_case_text(kValid, "tiny.yaml", {"diagnostics.reaches=[0, 32.5]"});
  EXPECT_EQ(reaches.diagnostics.reaches, (std::vector<Real>{0.0, 32.5}));
  expect_error(kValid, R"(diagnostics\.reaches.*expected a list of x positions)", {"diagnostics.reaches=3"});
  expect_error(kValid, R"(diagnostics\.gauges.*x = 32 is listed twice)", {"diagnostics.gauges=[2, 32, 32.0000001]"});
}

TEST(CaseReader, UnknownKeyNamesKeyAndLine) {
  expect_error(with("time:\n", "time:\n  ned: 2\n"), R"(^test\.yaml:13: time\.ned: unknown key)");
  expect_error(with("dp: 0.01\n", "dp: 0.01\nnumerik: {}\n"), R"(^test\.yaml:4: numerik: unknown key)");
  expect_error(with("    density: 1000\n", "    density: 1000\n    densty: 3\n"),
               R"(test\.yaml:7: materials\.water\.densty: unknown key)");
}

TEST(CaseReader, MissingKey) {
  expect_error(with("dp: 0.01\n", ""), R"(^test\.yaml:1: dp: required key is missing)");
  expect_error(with("  end: 0.1\n", ""), R"(time\.end: required key is missing)");
}

TEST(CaseReader, WrongType) {
  expect_error(with("dp: 0.01", "dp: small"), R"(^test\.yaml:3: dp: expected a number, got 'small')");
  expect_error(with("dimension: 2", "dimension: [2]"), R"(dimension: expected an integer, got a list)");
  expect_error(with("max: [0.1, 0.1]", "max: [0.1]"),
               R"(:9: geometry\[1\]\.box\.max: expected \[x, z\] \(or \[x, y, z\], y dropped in 2-D\), got 1 values)");
}

TEST(CaseReader, OutOfRange) {
  expect_error(with("density: 1000", "density: -1000"), R"(:6: materials\.water\.density: must be > 0 \(got -1000\))");
  expect_error(with("dp: 0.01\n", "dp: 0.01\nnumerics: {cfl: 0}\n"), R"(numerics\.cfl: must be > 0 \(got 0\))");
  expect_error(with("dimension: 2", "dimension: 4"), R"(dimension: must be 2 or 3)");
  expect_error(with("max: [0.1, 0.1]", "max: [0.1, -0.1]"), R"(geometry\[1\]\.box\.max: must be greater than min)");
  expect_error(with("dp: 0.01\n", "dp: 0.01\nwalls: {slip: coulomb, friction_angle: 30, turbulence: -5}\nnumerics: {boundary: extrapolated}\n"),
               R"(walls\.turbulence: must be >= 0 \(got -5\))");
}

TEST(CaseReader, UnknownChoiceAndMaterial) {
  const std::string bed = with("    density: 1000\n",
                               "    density: 1000\n    rheology: hbp\n    viscosity: 0.01\n"
                               "    sediment: {saturation: 1, softening: always}\n");
  expect_error(
      bed,
      R"(materials\.water\.sediment\.softening: unknown choice 'always' \(expected one of: with_debris, yielding\))");
  expect_error(with("kind: fluid", "kind: lava"),
               R"(geometry\[1\]\.kind: unknown choice 'lava' \(expected one of: boundary, fluid, sediment\))");
  expect_error(with("material: water", "material: mud"), R"(geometry\[1\]\.material: no material named 'mud')");
}

TEST(CaseReader, ConflictingKeys) {
  expect_error(with("dp: 0.01\n", "dp: 0.01\nwalls: {turbulence: 1000}\n"),
               R"(walls\.turbulence: only used with slip: coulomb)");
  expect_error(with("dp: 0.01\n", "dp: 0.01\nwalls: {slip: coulomb, friction_angle: 30, turbulence_column: 0.5}\n"
                                   "numerics: {boundary: extrapolated}\n"),
               R"(walls\.turbulence_column: only used with turbulence \(Voellmy's xi\) > 0)");
  expect_error(with("dp: 0.01\n", "dp: 0.01\nwalls: {slip: coulomb, friction_angle: 30, bed_turbulence: false}\n"
                                   "numerics: {boundary: extrapolated}\n"),
               R"(walls\.bed_turbulence: only used with turbulence \(Voellmy's xi\) > 0)");
  expect_error(with("  - box: {min: [0, 0], max: [0.1, 0.1]}\n",
                    "  - box: {min: [0, 0], max: [0.1, 0.1]}\n    tank: {min: [0, 0], max: [1, 1]}\n"),
               R"(geometry\[1\]\.tank: conflicts with 'box')");
  expect_error(with("    density: 1000\n", "    density: 1000\n    yield: {criterion: constant, tau_y: 1}\n"),
               R"(materials\.water\.yield: only used with rheology: hbp)");
  const std::string hbp = "    density: 1000\n    rheology: hbp\n    viscosity: 0.01\n";
  expect_error(with("    density: 1000\n", hbp + "    yield: {criterion: drucker_prager, phi: 30, tau_y: 1}\n"),
               R"(materials\.water\.yield\.tau_y: only used with criterion: constant)");
  expect_error(with("    density: 1000\n", hbp + "    yield: {criterion: constant, tau_y: 1, phi: 30}\n"),
               R"(materials\.water\.yield\.phi: only used with criterion: mohr_coulomb or drucker_prager)");
  expect_error(
      with("    density: 1000\n", hbp + "    yield: {criterion: drucker_prager, phi: 30, pore_pressure_ratio: 0.5}\n"),
      R"(materials\.water\.yield\.pore_pressure_ratio: only used with criterion: mohr_coulomb)");
  expect_error(with("dp: 0.01\n", "dp: 0.01\nnumerics: {viscosity: {model: laminar, operator: stress_tensor}, rheology_update: lagged}\n"),
               R"(numerics\.rheology_update: lagged works with the Morris viscous operator only)");
}

// The laws a case names arrive in the config as values, their derived constants computed.
TEST(CaseReader, MaterialLawsAsValues) {
  const CaseConfig c =
      read_case_text(with("    density: 1000\n",
                          "    density: 1000\n    rheology: hbp\n    viscosity: 0.01\n    mu_max: 50\n"
                          "    yield: {criterion: mohr_coulomb, phi: 45, pore_pressure_ratio: 0.25}\n"),
                     "tiny.yaml");
  const MaterialConfig& m = c.materials[0];
  ASSERT_TRUE(std::holds_alternative<HBP>(m.flow));
  EXPECT_DOUBLE_EQ(std::get<HBP>(m.flow).mu_max, 50.0);
  ASSERT_TRUE(std::holds_alternative<MohrCoulomb>(m.yield));
  EXPECT_NEAR(std::get<MohrCoulomb>(m.yield).tan_phi, 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(std::get<MohrCoulomb>(m.yield).pore_support, 0.25);

  // segregation: a beta in [0, 1], or each column's own from its profile
  const std::string debris = "    density: 2000\n    rheology: hbp\n    viscosity: 0.01\n"
                             "    yield: {criterion: mohr_coulomb, phi: 40}\n    pore_pressure: {segregation: ";
  const auto segregation = [&](const std::string& beta) {
    return with("    density: 1000\n", debris + beta + "}\n");
  };
  const PorePressureConfig fixed = *read_case_text(segregation("0.1"), "tiny.yaml").materials[0].pore_pressure;
  EXPECT_DOUBLE_EQ(fixed.segregation, 0.1);
  EXPECT_FALSE(fixed.segregation_from_profile);
  const PorePressureConfig own = *read_case_text(segregation("profile"), "tiny.yaml").materials[0].pore_pressure;
  EXPECT_TRUE(own.segregation_from_profile);
  EXPECT_TRUE(own.segregates());
  EXPECT_FALSE(read_case_text(segregation("0"), "tiny.yaml").materials[0].pore_pressure->segregates());
  expect_error(segregation("1.5"), R"(pore_pressure\.segregation: must be <= 1 \(got 1\.5\))");
  EXPECT_DOUBLE_EQ(read_case_text(segregation("profile, sorting_length: 0.01"), "tiny.yaml")
                       .materials[0].pore_pressure->sorting_length,
                   0.01);
  expect_error(segregation("0, sorting_length: 0.01"),
               R"(pore_pressure\.sorting_length: only used with segregation \(beta > 0 or profile\))");
  expect_error(segregation("profile, sorting_length: -1"), R"(pore_pressure\.sorting_length: must be >= 0)");
  expect_error(segregation("profiel"),
               R"(materials\.water\.pore_pressure\.segregation: expected beta in \[0, 1\] or profile, got 'profiel')");
}

// The application's sections come from the same document, read by the application; their
// keys are checked like every other.
TEST(CaseReader, ApplicationSettingsBesideThePhysics) {
  const std::string text =
      std::string(kValid) +
      "insitu: {pipelines: [extracts], every_steps: 5}\ncheckpoint: {keep: 2}\noutput: {vtk: false}\n";
  const app::RunCase r = app::read_run_case_text(text, "tiny.yaml", {});
  EXPECT_EQ(r.cfg.name, "tiny");
  ASSERT_EQ(r.settings.insitu.pipelines.size(), 1u);
  EXPECT_EQ(r.settings.insitu.every_steps, 5u);
  EXPECT_EQ(r.settings.checkpoint.keep, 2);
  EXPECT_FALSE(r.settings.output.vtk);
  const auto error = [](const std::string& t) {
    try {
      app::read_run_case_text(t, "tiny.yaml", {});
    } catch (const CaseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_TRUE(std::regex_search(error(std::string(kValid) + "output: {vtk: false, png: true}\n"),
                                std::regex(R"(tiny\.yaml:\d+: output\.png: unknown key)")));
  EXPECT_TRUE(
      std::regex_search(error(std::string(kValid) + "outputs: {vtk: false}\n"), std::regex(R"(outputs: unknown key)")));
  // the physics alone does not read them
  expect_error(std::string(kValid) + "output: {vtk: false}\n", R"(output: unknown key)");
}

TEST(CaseReader, NothingThatMoves) {
  expect_error(with("    kind: fluid\n", "    kind: boundary\n"), R"(geometry: has no fluid or sediment region)");
}

TEST(CaseReader, MalformedYaml) {
  expect_error("dimension: 2\ndp: [0.1\n", R"(^test\.yaml:3: malformed YAML)");
  expect_error("", R"(the file is empty)");
  expect_error("- 1\n- 2\n", R"(\(top level\): expected a map of keys, got a list)");
}

// yaml-cpp keeps both pairs of a repeated key and reads the first: every map of the
// document is checked, and the message names both lines.
TEST(CaseReader, DuplicateKeysNameBothLines) {
  expect_error(with("dp: 0.01\n", "dp: 0.01\ndp: 0.02\n"),
               R"(^test\.yaml:4: dp: duplicate key \(first given at line 3)");
  expect_error(with("    density: 1000\n", "    density: 1000\n    density: 1200\n"),
               R"(^test\.yaml:7: materials\.water\.density: duplicate key \(first given at line 6)");
  expect_error(with("    kind: fluid\n", "    kind: fluid\n    kind: sediment\n"),
               R"(^test\.yaml:11: geometry\[1\]\.kind: duplicate key \(first given at line 10)");
  expect_error(with("  end: 0.1\n", "  end: 0.1\n  end: 0.2\n"), R"(time\.end: duplicate key)");
  // the same value twice is still a mistake (one of them was meant to be another key)
  expect_error(with("  water:\n", "  water:\n    density: 1000\n"), R"(materials\.water\.density: duplicate key)");
  // flow style too
  expect_error(with("{min: [0, 0], max: [0.2, 0.2]}", "{min: [0, 0], max: [0.2, 0.2], min: [0, 0]}"),
               R"(geometry\[0\]\.tank\.min: duplicate key)");
}

TEST(CaseReader, MissingFile) {
  try {
    read_case_file("/nonexistent/case.yaml");
    FAIL() << "no error";
  } catch (const CaseError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/case.yaml: no such case file");
  }
}

}  // namespace
}  // namespace df
