# USGS debris-flow flume, gate-release experiments (rigid rough bed): about 10 m^3 of
# sand-gravel-mud behind the headgate, released by the doors' measured opening. The
# data: tests/data/usgs_flume_SGM_rough_x32m.csv and _x66m.csv (Iverson et al. 2010).
# Compare: scripts/compare_flume.py runs/usgs_gate_release (docs/validation.md).
#
# The model (docs/model.md; every parameter and its source: docs/validation.md): the bed
# a Coulomb friction law at the measured basal friction angle with Voellmy's resistance
# on the depth-averaged speed (xi), the debris's pore pressure evolving by D-Claw's
# dilatancy and drainage with George & Iverson's (2014) measured SGM values, the coarse
# grains' segregation to the front (Gray & Kokelaar's beta), Table 1's viscosity. Two
# fitted parameters, xi and beta, fitted together once at dp 0.025 (with the symplectic
# scheme, which the case ran until 2026-12-24). The arrivals at dp 0.1, 0.05 and 0.025:
# 3.70 / 3.72 / 3.72 s at 32 m, 6.64 / 6.62 / 6.84 s at 66 m (docs/validation.md, "The
# time step"); with the Courant number 0.2 of before 2026-12-25 3.72 / 3.70 / 3.74 and
# 6.72 / 6.68 / 6.84 s, and at dp 0.0125 3.74 / 7.04 s ("Gate release against the gauges").
#
# Bed-aligned coordinates: x along the bed from the headgate, z normal to it, y across
# (3-D); gravity tilted by the 31 degree slope. Geometry after George & Iverson's D-Claw
# set-up: the hopper polygon, a vertical gate face, 31 degrees to x = 78 m, then a
# 10 m arc to 2.5 degrees and a runout pad. Run in 3-D with --set dimension=3 (vectors
# carry [x, y, z]; y is dropped in 2-D).
name: usgs_gate_release
description: USGS flume gate release, 9.9 m^3 SGM, rigid bed
dimension: 2
dp: 0.05                                 # about 5 minutes on one core in 2-D; docs/validation.md
domain: {min: [-6.0, -1.8, -1.0], max: [100.0, 1.8, 10.5]}
gravity: [5.0525, 0.0, -8.4088]          # 9.81 (sin 31, 0, -cos 31)
materials:
  debris:                                # SGM (George & Iverson 2014, Table 2; the paper's Table 1)
    density: 2076                        # rho_s m0 + rho_f (1 - m0): 2700, 1100, m0 = 0.61
    rheology: hbp
    viscosity: 0.02                      # Table 1
    m: 100
    n: 1
    yield: {criterion: mohr_coulomb, phi: 40, cohesion: 0}
    # sigma' and m of each particle, from a hydrostatic start: GI14's measured values
    # (the defaults: m0 0.61, m_crit 0.64, k0 2.5e-11 m^2, mu_f 0.005 Pa s, ...), and the
    # coarse grains' segregation to the front with Gray & Kokelaar's beta, fitted at dp
    # 0.025 to the drained head at 66 m (docs/validation.md, "xi and beta fitted together")
    pore_pressure: {column: 0.5, segregation: 0.08}
    mu_max: 2000                         # not numerical here: the hopper's creep, and the arrivals, move with it (docs/validation.md)
time:
  end: 20.0
  output_interval: 0.5
numerics:
  # the time step's Courant number: 0.3 since 2026-12-25 (0.2, the solver's default, before);
  # at dp 0.05 the arrivals with 0.2 / 0.3 / 0.4 are within 0.9 %, about as close as two runs
  # whose lattices differ by 1e-6 dp (docs/validation.md, "The time step")
  cfl: 0.3
  # one evaluation a step: the leapfrog (Verlet is unstable in the viscous plug at fine dp)
  # and the rheology from the force pass's own pairs; within 0.5 % of the symplectic
  # scheme's arrivals at dp 0.025, 1.6 times faster (docs/validation.md, docs/model.md)
  integrator: leapfrog
  rheology_update: lagged
  expected_max_speed: 12
  viscosity: {model: laminar}
  boundary: extrapolated                 # wall pressure from the flow (docs/model.md, "Walls")
walls:
  slip: coulomb
  friction_angle: 40.7                   # the rough bed's, measured (GI14 Table 2)
  turbulence: 2000                       # Voellmy's xi (m/s^2), fitted to the arrivals at 32 and 66 m (dp 0.025)
  turbulence_column: 0.5                 # ... on the depth-averaged speed of 0.5 m columns
diagnostics:
  interval: 0.02
  gauges: [2, 32, 66, 90]
  reaches: [0, 32, 66]                   # volume_behind_0: what the hopper still holds
  gauge_width: 1.0
  centre_half_width: 0.25
  front_depth: 0.01                      # front_h_x: the front by thickness (1 cm over the 1 m window, as the arrivals)
geometry:
  # the side walls (3-D) smooth: free slip, as D-Claw's and the 2-D slice's flume, whose
  # bed alone is rough (docs/model.md, "Walls"); 1.9 m high, above the headgate's top
  # (1.886 m) and the hopper's debris (1.63 m), which spilled over 1.6 m walls in 3-D and
  # ran inside them (docs/validation.md, "The gate release in 3-D")
  - flume: {upstream: -4.8, bend: 78, radius: 10, slope: 31, end_slope: 2.5, runout: 15,
            width: 2.0, wall_height: 1.9, layers: 3, side_walls: smooth}
  # the hopper's back wall and the headgate (vertical in true coordinates)
  - wall: {from: [-4.7, 0], to: [-3.534, 1.866], side: left, layers: 3, width: [-1.0, 1.0]}
  - wall:
      from: [0, 0]
      to: [-1.133, 1.886]
      side: right
      layers: 3
      width: [-1.0, 1.0]
      gate:
        opening: centre_out             # the two doors swing open from the middle
        # opened fraction 1 - cos(door angle), the four measured openings averaged
        # (usgs_flume_headgate_door_angle_vs_time.csv)
        schedule: [[0.0, 0.0], [0.1, 0.0044], [0.2, 0.0177], [0.3, 0.0398], [0.35, 0.0599],
                   [0.4, 0.122], [0.45, 0.2077], [0.5, 0.3063], [0.55, 0.4186], [0.6, 0.5409],
                   [0.65, 0.6837], [0.7, 0.825], [0.75, 0.9851], [0.8, 1.0]]
  - polygon:
      vertices: [[-4.7, 0], [-4.181, 0.830], [-0.979, 1.629], [0, 0]]
      width: [-1.0, 1.0]
    kind: fluid
    material: debris
