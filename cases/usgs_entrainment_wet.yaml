# USGS debris-flow flume, entrainment experiments (the paper's cases): 6 m^3 of
# water-saturated SGM released at the headgate over a wet erodible bed (S = 1): 47 m long and 12 cm thick from x = 6 m;
# --set materials.bed.sediment.saturation=0.5 for partial saturation.
# Bed-aligned coordinates, geometry and gate as cases/usgs_gate_release.yaml; the 6 m^3
# fill is the hopper below the true-horizontal line through the gate's top.
# The three cases (rigid, dry, wet) differ only in the bed; compare their fronts with
# scripts/compare_flume.py (docs/validation.md).
name: usgs_entrainment_wet
description: USGS flume, 6 m^3 release over a wet bed
dimension: 2
dp: 0.03                                 # the bed 4 layers; docs/validation.md
domain: {min: [-6.0, -1.8, -1.0], max: [100.0, 1.8, 10.5]}
gravity: [5.0525, 0.0, -8.4088]          # 9.81 (sin 31, 0, -cos 31)
materials:
  debris:                                # SGM, as cases/usgs_gate_release.yaml (GI14 Table 2; Table 1)
    density: 2076                        # rho_s m0 + rho_f (1 - m0): 2700, 1100, m0 = 0.61
    rheology: hbp
    viscosity: 0.02                      # Table 1
    m: 100
    n: 1
    yield: {criterion: mohr_coulomb, phi: 40, cohesion: 0}
    # sigma' and m of each particle, from a hydrostatic start (GI14's measured values)
    pore_pressure: {column: 0.5, segregation: 0.08}   # beta: the gate release's fit (dp 0.025)
    mu_max: 2000
  bed:                                   # Table 1's bed sediment
    density: 1650
    rheology: hbp
    viscosity: 0.02
    m: 100
    n: 1
    yield: {criterion: drucker_prager, phi: 40, cohesion: 1}
    mu_max: 10000
    # the wet bed nears liquefaction: the pore water's sound speed in (3.8) is 1.5 times
    # the bed's (120 m/s), so lambda = S 2.25 rho_w / rho_bed, up to 0.98; softened by (3.9)
    # with debris in its support, the paper's rule
    sediment: {saturation: 1, saturated_density: 1750, lambda_max: 0.98, water: {sound_speed: 180},
               softening: with_debris}
time:
  end: 12.0
  output_interval: 0.5
numerics:
  cfl: 0.2
  integrator: symplectic
  expected_max_speed: 12
  viscosity: {model: laminar}
  boundary: extrapolated                 # wall pressure from the flow (docs/model.md, "Walls")
phase_change: {criterion: rate}        # erosion at Iverson's (2012) rate (docs/model.md, "Erosion at a rate")
walls:                                   # the rough bed, as cases/usgs_gate_release.yaml
  slip: coulomb
  friction_angle: 40.7                   # measured (GI14 Table 2)
  turbulence: 2000                       # Voellmy's xi, the gate release's fit (dp 0.025)
  turbulence_column: 0.5
diagnostics:
  interval: 0.02
  gauges: [2, 32, 66, 90]
  gauge_width: 1.0
  centre_half_width: 0.25
  front_depth: 0.01                      # front_h_x: the front by thickness (1 cm over the 1 m window, as the arrivals)
  bed_cell: 0.5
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
      vertices: [[-3.687, 0], [0, 0], [-0.978, 1.627]]
      width: [-1.0, 1.0]
    kind: fluid
    material: debris
  - box: {min: [6.0, -1.0, 0.0], max: [53.0, 1.0, 0.12]}   # 47 m of bed, 12 cm thick
    kind: sediment
    material: bed
# maps and extracts during the run (pipelines/, docs/insitu.md): erosion depth,
# pore-pressure ratio, phases, and the CSV and particle extracts; at the end a movie per
# map and the summary figure
insitu:
  pipelines: [erosion_depth, pore_pressure_ratio, yielded_phase, extracts]
  every: 0.1                             # the extracts every 0.1 s
  render_every: 2                        # the maps every 0.2 s
  image_size: [1280, 400]
  particle_extract_every: 10
  window: [20, 5]                        # side views: 20 m behind to 5 m ahead of the front
  vertical_exaggeration: 4
  # the bed is 0.12 m thick; the debris's lambda evolves from the hydrostatic 0.53, the
  # bed's is up to 0.98
  ranges: {erosion_depth: [-0.12, 0.12], lambda: [0.5, 1.0]}
  gauge_data: ../tests/data/usgs_flume_SGM_rough_x{x}m.csv
