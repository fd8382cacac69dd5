# The USGS gate release with the project's earlier model, kept as the record of
# docs/validation.md ("The earlier model"): no-slip walls, the debris viscosity fitted at
# dp 0.1 and a constant pore support of 0.95 (the entrainment cases' debris). It is a fit
# at one resolution (the arrivals move by 4-14 % from dp 0.1 to 0.05, and by several per
# cent with round-off). cases/usgs_gate_release.yaml is the converged model.
#
# Bed-aligned coordinates: x along the bed from the headgate, z normal to it, y across
# (3-D); gravity tilted by the 31 degree slope. Geometry after George & Iverson's D-Claw
# set-up: the hopper polygon, a vertical gate face, 31 degrees to x = 78 m, then a
# 10 m arc to 2.5 degrees and a runout pad. Run in 3-D with --set dimension=3 (vectors
# carry [x, y, z]; y is dropped in 2-D).
name: usgs_gate_release_noslip
description: USGS flume gate release, 9.9 m^3 SGM, rigid bed, the earlier no-slip model
dimension: 2
dp: 0.1                                  # validated at 0.1 (2-D); docs/validation.md
domain: {min: [-6.0, -1.8, -1.0], max: [100.0, 1.8, 10.5]}
gravity: [5.0525, 0.0, -8.4088]          # 9.81 (sin 31, 0, -cos 31)
materials:
  debris:                                # SGM: Table 1's debris, recalibrated (docs/validation.md)
    density: 1650
    rheology: hbp
    # calibrated against the arrival times at 32 and 66 m (2-D, dp = 0.1); Table 1's
    # 0.02 m^2/s goes with a wall that lets the flow slip, which ours does not
    viscosity: 0.005
    m: 100
    n: 1
    # the pore fluid carries most of the weight: the measured basal pore pressure is
    # 0.9 to 0.95 of the normal stress while the flow passes
    yield: {criterion: mohr_coulomb, phi: 40, cohesion: 0, pore_pressure_ratio: 0.95}
    mu_max: 2000
time:
  end: 20.0
  output_interval: 0.5
numerics:
  cfl: 0.2
  integrator: symplectic
  expected_max_speed: 12
  viscosity: {model: laminar}
  boundary: extrapolated                 # wall pressure from the flow (docs/model.md, "Walls")
diagnostics:
  interval: 0.02
  gauges: [2, 32, 66, 90]
  gauge_width: 1.0
  centre_half_width: 0.25
geometry:
  # side walls (3-D) 1.9 m high: above the headgate's top and the hopper's debris (1.63 m)
  - flume: {upstream: -4.8, bend: 78, radius: 10, slope: 31, end_slope: 2.5, runout: 15,
            width: 2.0, wall_height: 1.9, layers: 3}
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
