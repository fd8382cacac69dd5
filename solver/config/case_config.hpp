// A case, read once from YAML (config/case_reader.cpp) into this validated struct.
// Everything here is SI. Vectors hold `dimension` meaningful components: 2-D cases
// live in the x-z plane, so a 2-D vector is [x, z].
#pragma once

#include "core/types.hpp"
#include "rheology/laws.hpp"
#include "rheology/pore_pressure.hpp"
#include "shapes/shape.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace df {

// Which yielding bed particles are softened by (3.9): those with debris in their support
// (the paper's rule), or every yielding one (mobilised bed keeps its pore pressure).
enum class Softening { WithDebris, Yielding };

struct SedimentConfig {
  Real saturation = 0;         // S in [0, 1]: scales the pore-water pressure (3.8)
  Real saturated_density = 0;  // rho_sat; the bed's reference density is interpolated by S
  Real water_density = 1000;   // rho_0,w of (3.8)
  Real water_sound_speed = 0;  // C_s0,w of (3.8); 0 = the sediment's own sound speed
  Real water_gamma = 7;
  Real lambda_max = 0.9;  // clamp of the pore-pressure ratio, < 1
  Softening softening = Softening::WithDebris;
};

struct MaterialConfig {
  std::string name;
  Real density = 0;      // reference density rho_0 (dry or debris density)
  Real sound_speed = 0;  // C_s0; 0 = chosen from numerics.expected_max_speed
  Real gamma = 7;
  Real nu = 0;                                      // kinematic viscosity (K = rho nu for HBP)
  FlowLaw flow;                                     // rheology: newtonian or hbp (rheology/laws.hpp)
  YieldLaw yield;                                   // yield: its criterion and parameters
  std::optional<SedimentConfig> sediment;           // present for bed materials
  std::optional<PorePressureConfig> pore_pressure;  // the debris's evolving pore pressure

  // rho_0 the EOS uses: for a bed, rho_b + S (rho_sat - rho_b).
  Real reference_density() const {
    if (sediment && sediment->saturated_density > 0)
      return density + sediment->saturation * (sediment->saturated_density - density);
    return density;
  }
};

enum class ParticleKind { Boundary, Fluid, Sediment };
enum class InitialPressure { Hydrostatic, Zero };

// One entry of the geometry list: a shape (shapes/, read through the registry) and
// what fills it.
struct PrimitiveConfig {
  std::string where;  // "case.yaml:40: geometry[2]", for messages
  int line = 0;
  ParticleKind kind = ParticleKind::Fluid;
  int material = 0;
  std::string shape_key;               // box, tank, ...
  std::shared_ptr<const Shape> shape;  // its own config, generator and count
  Frame frame;
  Vec3 velocity{0, 0, 0};
  InitialPressure pressure = InitialPressure::Hydrostatic;

  // The shape as its own type (tests, tools); throws std::bad_cast if it is another.
  template <class S>
  const S& shape_as() const {
    return dynamic_cast<const S&>(*shape);
  }
};

enum class ViscosityModel { Artificial, Laminar };
// verlet: the paper's; symplectic: DualSPHysics' predictor-corrector (two evaluations a
// step); leapfrog: kick-drift with the density summed after the kick (one evaluation and
// a density-rate pass a step; docs/model.md, "Time integration")
enum class Integrator { Verlet, Symplectic, Leapfrog };
// How the viscous term of (1.2) is discretised for viscoplastic cases: the Morris-type
// operator with the particles' mu_eff, or the paper's sum m_j (tau_i + tau_j)/(rho_i rho_j) grad W.
enum class ViscousOperator { Morris, StressTensor };
enum class DiffusionModel { None, Molteni, Fourtakas };
// When a viscoplastic run's rheology (velocity gradient, mu_eff, tau_y, lambda, yield) is
// computed: in a pass of its own before each force pass (current), or from the velocity
// gradient the force pass gathers on its own pairs, for the next evaluation's force pass
// (lagged: one neighbour pass fewer per evaluation, mu_eff one evaluation old; docs/model.md)
enum class RheologyUpdate { Current, Lagged };
// How boundary particles get their pressure: Dynamic Boundary Conditions (their density
// by continuity), or extrapolated from the fluid around them (Adami, Hu & Adams 2012).
enum class BoundaryModel { Dynamic, Extrapolated };

struct NumericsConfig {
  Real cfl = 0.2;
  Real coefh = 1.0;
  ViscosityModel viscosity = ViscosityModel::Artificial;
  Real alpha = 0.01;  // Monaghan artificial viscosity
  ViscousOperator viscous_operator = ViscousOperator::Morris;
  DiffusionModel diffusion = DiffusionModel::Fourtakas;
  BoundaryModel boundary = BoundaryModel::Dynamic;
  Real delta = 0.1;
  Real expected_max_speed = 0;   // 0 = sqrt(2 g H) of the initial fluid column
  Real sound_speed_factor = 10;  // C_s0 = factor * expected_max_speed when a material gives none
  Integrator integrator = Integrator::Verlet;
  int verlet_steps = 40;
  RheologyUpdate rheology_update = RheologyUpdate::Current;
  Real neighbour_skin = 0.15;  // Verlet-list skin, as a fraction of the support 2h
  NeighbourSearch neighbour_search = NeighbourSearch::Lists;  // lists, cells or walk (no lists held)
  int cell_subdivision = 1;  // cell_size: full (1: support + skin wide) or half (2; walk's default)
  Real dt_max = 0;             // 0 = no upper bound on the time step
  Real dt_fixed = 0;           // > 0: this time step, whatever the stability limits say
};

// How moving particles meet the walls (boundary particles): no-slip (the walls show the
// mirrored velocity in the viscous terms), or Coulomb friction on a free-slip wall,
// tau_b = (1 - lambda) sigma_n tan(phi_bed) against the slip, independent of dp (docs/model.md,
// "Walls"). With coulomb, the static bed's surface is a Coulomb surface too, with the
// friction angle of the material sliding over it (physics/basal_friction.hpp).
enum class WallSlip { NoSlip, Coulomb };
struct WallConfig {
  WallSlip slip = WallSlip::NoSlip;
  Real friction_angle = 0;  // phi_bed (degrees), Coulomb
  Real slip_speed = 0.01;   // m/s: below this slip speed the friction's direction is regularised
  Real turbulence = 0;      // Voellmy's xi (m/s^2): a resistance rho g |u|^2 / xi besides the friction; 0 = none
  // > 0: Voellmy's |u| is the depth-averaged speed of the flow's column of this width (m,
  // along x and y), as in the depth-averaged models; 0: each particle's own slip
  Real turbulence_column = 0;
  // whether the static bed's surface (phase_change with walls.slip: coulomb) resists with
  // Voellmy's term too; false: with the sliding material's Coulomb friction alone, the
  // traction of Iverson's (2012) entrainment balance (docs/model.md, "Erosion decided by stress")
  bool bed_turbulence = true;
  // moving particles that cross a wall's wetted face (of a shape that knows its faces:
  // flume, channel, wall, tank) are put back on it, their velocity into the wall removed
  // (physics/wall_surface.hpp; docs/model.md, "Walls"); false: the walls' pressure alone
  bool impermeable = true;
};

// Stops a run that is blowing up, before it fills the disk with NaNs.
struct GuardConfig {
  bool enabled = true;
  Real density_band = 0.5;  // |rho / rho_0 - 1| must stay below this
  Real speed_factor = 10;   // speeds must stay below this times the expected maximum speed
};

// What mobilises a static bed particle (docs/model.md, "Erosion"): the paper's test on
// its capped viscosity times its shear rate (viscosity), the stress the flow puts on
// its column against the bed's Drucker-Prager strength at its depth (stress), or that
// stress's excess at the bed's surface eroding it at Iverson's (2012) rate (rate).
enum class ErosionCriterion { Viscosity, Stress, Rate };

struct PhaseChangeConfig {
  bool enabled = true;
  ErosionCriterion criterion = ErosionCriterion::Viscosity;
  // stress: a bed particle fails when its column has been overloaded at its depth this
  // long (s); rate: a column's surface erodes once overloaded this long. Longer than the
  // sound's crossing time, so acoustic spikes fail nothing
  Real failure_time = 0;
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
  Real interval = 0;             // diagnostics.csv every this much simulated time; 0 = output_interval
  int front_min_neighbours = 3;  // flowing neighbours a particle needs to count for the front
  Real bed_cell = 0;             // erosion grid cell (m); 0 = 4 dp
  std::vector<Real> gauges;      // x of the gauge sections (m)
  std::vector<Real> reaches;     // x of sections: the flowing volume upstream of each (where the mass is)
  Real gauge_width = 0;          // window along x (m); 0 = 4 dp
  Real centre_half_width = 0;    // 3-D: window across the channel centre y = centre_y; 0 = 4 dp
  Real centre_y = 0;
  // > 0: front_h_x, the furthest flowing particle with at least this flow thickness (m)
  // over the gauge window behind it (diagnostics/flow_diagnostics.cpp); 0 = not written
  Real front_depth = 0;
};

// Initial positions of the moving particles displaced by a seeded pseudo-random amount,
// for ensembles of runs that differ only by a perturbation far below any physical scale
// (a run at dp 0.1 m is chaotic at the scale of its particles: round-off alone moves the
// flume's arrivals by several per cent; docs/validation.md).
struct PerturbationConfig {
  Real amplitude = 0;  // in dp: each coordinate moved by up to +-amplitude dp; 0 = off
  int seed = 0;
};

struct DomainConfig {
  bool given = false;  // else: bounding box of the particles plus a margin
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  std::array<bool, 3> periodic{false, false, false};
};

// The physics of a case. The application's settings (in situ, checkpoints, output) are
// read from the same document by the application (app/app_settings.hpp).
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
  WallConfig walls;
  PhaseChangeConfig phase_change;
  DiagnosticsConfig diagnostics;
  GuardConfig guard;
  PerturbationConfig perturbation;
};

}  // namespace df
