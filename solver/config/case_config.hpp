// A case, read once from YAML (config/case_reader.cpp) into this validated struct.
// Everything here is SI. Vectors hold `dimension` meaningful components: 2-D cases
// live in the x-z plane, so a 2-D vector is [x, z].
#pragma once

#include "core/types.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace df {

using Vec3 = std::array<Real, 3>;

enum class Rheology { Newtonian, HBP };
enum class YieldCriterion { None, Constant, MohrCoulomb, DruckerPrager };

// Which yielding bed particles are softened by (3.9): those with debris in their support
// (the paper's rule), or every yielding one (mobilised bed keeps its pore pressure).
enum class Softening { WithDebris, Yielding };

struct SedimentConfig {
  Real saturation = 0;            // S in [0, 1]: scales the pore-water pressure (3.8)
  Real saturated_density = 0;     // rho_sat; the bed's reference density is interpolated by S
  Real water_density = 1000;      // rho_0,w of (3.8)
  Real water_sound_speed = 0;     // C_s0,w of (3.8); 0 = the sediment's own sound speed
  Real water_gamma = 7;
  Real lambda_max = 0.9;          // clamp of the pore-pressure ratio, < 1
  Softening softening = Softening::WithDebris;
};

struct MaterialConfig {
  std::string name;
  Real density = 0;       // reference density rho_0 (dry or debris density)
  Real sound_speed = 0;   // C_s0; 0 = chosen from numerics.expected_max_speed
  Real gamma = 7;
  Rheology rheology = Rheology::Newtonian;
  Real nu = 0;            // kinematic viscosity (K = rho nu for HBP)
  Real m = 100;           // Papanastasiou exponent (HBP)
  Real n = 1;             // power-law index (HBP)
  YieldCriterion yield = YieldCriterion::None;
  Real tau_y = 0;         // constant yield stress (Pa)
  Real phi_deg = 0;       // friction angle (MC, DP)
  Real cohesion = 0;      // cohesion (Pa)
  Real pore_pressure_ratio = 0;  // MC only: share of the pressure carried by pore fluid
  Real mu_max = 0;        // cap on the effective viscosity (Pa s); 0 = no cap
  std::optional<SedimentConfig> sediment;  // present for bed materials

  // rho_0 the EOS uses: for a bed, rho_b + S (rho_sat - rho_b).
  Real reference_density() const {
    if (sediment && sediment->saturated_density > 0)
      return density + sediment->saturation * (sediment->saturated_density - density);
    return density;
  }
};

enum class ParticleKind { Boundary, Fluid, Sediment };
enum class Shape { Box, Tank, Polygon, Channel, Wall, Flume };
enum class GateOpening { BottomUp, CentreOut };

// A wall that opens: its particles are removed as the opened fraction f(t) (piecewise
// linear through `schedule`, non-decreasing, 0 closed to 1 open) passes their place along
// the opening (from the wall's start for bottom_up, from the channel centre outwards for
// centre_out, which is bottom_up in 2-D).
struct GateConfig {
  GateOpening opening = GateOpening::BottomUp;
  std::vector<std::array<Real, 2>> schedule;  // [t, f]
};
enum class InitialPressure { Hydrostatic, Zero };

// A rigid placement: local coordinates are rotated by angle_deg in the x-z plane
// (positive tilts local +x downwards, i.e. a slope descending along +x) and shifted
// by origin.
struct Frame {
  Vec3 origin{0, 0, 0};
  Real angle_deg = 0;
};

struct PrimitiveConfig {
  std::string where;  // "case.yaml:40: geometry[2]", for messages
  int line = 0;
  ParticleKind kind = ParticleKind::Fluid;
  int material = 0;
  Shape shape = Shape::Box;
  Frame frame;
  Vec3 velocity{0, 0, 0};
  InitialPressure pressure = InitialPressure::Hydrostatic;
  // box and tank interior
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  // tank and channel walls
  int layers = 3;
  bool open_top = true;
  // polygon: vertices in the local x-z plane, extruded over [width_min, width_max] in y (3-D)
  std::vector<std::array<Real, 2>> vertices;
  Real width_min = 0, width_max = 0;
  // channel: floor along local x in [0, length], side walls at |y| = width/2 (3-D)
  Real length = 0;
  Real width = 0;
  Real wall_height = 0;
  bool end_wall_upstream = false;
  bool end_wall_downstream = false;
  // wall: a segment in the local x-z plane, `layers` thick on its `left` (or right) side
  // looking from `from` to `to`, across [width_min, width_max] in 3-D
  std::array<Real, 2> from{0, 0}, to{0, 0};
  bool left = true;
  std::optional<GateConfig> gate;
  // flume: a floor along local x from `upstream` to `bend` at the frame's slope, then an
  // arc of `radius` turning it up to `end_slope` (degrees, true), then `runout` straight;
  // side walls `wall_height` high at |y| = width/2 in 3-D
  Real upstream = 0;
  Real bend = 0;
  Real radius = 0;
  Real slope = 0;      // the straight part's slope (degrees, true): sets the arc's turn
  Real end_slope = 0;
  Real runout = 0;
};

enum class ViscosityModel { Artificial, Laminar };
enum class Integrator { Verlet, Symplectic };
// How the viscous term of (1.2) is discretised for viscoplastic cases: the Morris-type
// operator with the particles' mu_eff, or the paper's sum m_j (tau_i + tau_j)/(rho_i rho_j) grad W.
enum class ViscousOperator { Morris, StressTensor };
enum class DiffusionModel { None, Molteni, Fourtakas };
// How boundary particles get their pressure: Dynamic Boundary Conditions (their density
// by continuity), or extrapolated from the fluid around them (Adami, Hu & Adams 2012).
enum class BoundaryModel { Dynamic, Extrapolated };

struct NumericsConfig {
  Real cfl = 0.2;
  Real coefh = 1.0;
  ViscosityModel viscosity = ViscosityModel::Artificial;
  Real alpha = 0.01;                 // Monaghan artificial viscosity
  ViscousOperator viscous_operator = ViscousOperator::Morris;
  DiffusionModel diffusion = DiffusionModel::Fourtakas;
  BoundaryModel boundary = BoundaryModel::Dynamic;
  Real delta = 0.1;
  Real expected_max_speed = 0;       // 0 = sqrt(2 g H) of the initial fluid column
  Real sound_speed_factor = 10;      // C_s0 = factor * expected_max_speed when a material gives none
  Integrator integrator = Integrator::Verlet;
  int verlet_steps = 40;
  Real neighbour_skin = 0.15;        // Verlet-list skin, as a fraction of the support 2h
  Real dt_max = 0;                   // 0 = no upper bound on the time step
  Real dt_fixed = 0;                 // > 0: this time step, whatever the stability limits say
};

// Stops a run that is blowing up, before it fills the disk with NaNs.
struct GuardConfig {
  bool enabled = true;
  Real density_band = 0.5;   // |rho / rho_0 - 1| must stay below this
  Real speed_factor = 10;    // speeds must stay below this times the expected maximum speed
};

// Checkpoints of the full state, in <run>/checkpoints/.
struct CheckpointConfig {
  std::uint64_t every_steps = 0;  // 0: not by steps
  Real every_seconds = 0;         // wall-clock seconds; 0: not by time
  int keep = 3;                   // the newest this many are kept
};

struct PhaseChangeConfig {
  bool enabled = true;
  // yielded when the equivalent stress mu_eff g reaches this fraction of tau_y (0.8:
  // the Papanastasiou factor of mu_eff has fallen to about 1/2, m g = 1.6)
  Real yield_stress_ratio = 0.8;
  // a mobile sediment particle slower than this and not yielded for rest_time becomes
  // static again
  Real rest_speed = 0.01;
  Real rest_time = 0.05;
};

struct TimeConfig {
  Real end = 0;
  Real output_interval = 0;
};

// Diagnostics evaluated at output time (solver/diagnostics), in bed-aligned coordinates.
struct DiagnosticsConfig {
  Real interval = 0;               // diagnostics.csv every this much simulated time; 0 = output_interval
  int front_min_neighbours = 3;    // flowing neighbours a particle needs to count for the front
  Real bed_cell = 0;               // erosion grid cell (m); 0 = 4 dp
  std::vector<Real> gauges;        // x of the gauge sections (m)
  Real gauge_width = 0;            // window along x (m); 0 = 4 dp
  Real centre_half_width = 0;      // 3-D: window across the channel centre y = centre_y; 0 = 4 dp
  Real centre_y = 0;
};

// In-situ pipelines (adaptors/catalyst), run every `every` seconds simulated or every
// `every_steps` steps.
struct InsituConfig {
  std::vector<std::string> pipelines;  // shipped names (pipelines/<name>.py) or paths
  Real every = 0;
  std::uint64_t every_steps = 0;
  std::array<int, 2> image_size{1280, 480};
  std::string output = "insitu";       // folder in the run directory
  int particle_extract_every = 10;     // extracts.py writes particles every this many calls
  bool start_xvfb = true;              // start an X server for rendering when there is no DISPLAY
  // the side views: a window from window[0] m behind the front to window[1] m ahead,
  // heights drawn vertical_exaggeration times their scale
  std::array<Real, 2> window{20, 5};
  Real vertical_exaggeration = 4;
  int render_every = 1;                // images every this many calls; extracts every call
  // colour ranges, fixed over the run (m; -)
  std::array<Real, 2> erosion_range{-0.2, 0.2};
  std::array<Real, 2> lambda_range{0, 1};
  bool movie = true;                   // at the end: <stem>.mp4 per image series (needs ffmpeg)
  bool summary = true;                 // at the end: summary.png
  std::string gauge_data;              // measured series per gauge: a path with {x} for the gauge's x
};

struct OutputConfig {
  bool vtk = true;
  bool diagnostics = true;
};

struct DomainConfig {
  bool given = false;  // else: bounding box of the particles plus a margin
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  std::array<bool, 3> periodic{false, false, false};
};

struct CaseConfig {
  std::string name;
  std::string source;  // path of the YAML file
  int dimension = 2;
  Real dp = 0;
  DomainConfig domain;
  Vec3 gravity{0, 0, -9.81};
  std::vector<MaterialConfig> materials;
  std::vector<PrimitiveConfig> geometry;
  TimeConfig time;
  NumericsConfig numerics;
  PhaseChangeConfig phase_change;
  DiagnosticsConfig diagnostics;
  InsituConfig insitu;
  GuardConfig guard;
  CheckpointConfig checkpoint;
  OutputConfig output;
};

}  // namespace df
