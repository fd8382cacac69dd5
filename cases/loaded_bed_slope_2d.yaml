# A 12 cm dry bed on a 31 degree infinite slope (periodic along x, bed-aligned
# coordinates, gravity tilted), loaded by a debris layer at rest on it: does the bed hold?
# Erosion is decided by stress (phase_change.criterion: stress, docs/model.md "Erosion"):
# at depth d the shear g sin31 (rho_d h_d + rho_b d) against the Drucker-Prager strength
# a g cos31 (rho_d h_d + rho_b d) + k. The bed (phi = 15 deg, c = 725 Pa: a = 0.327,
# k = 885 Pa) holds bare (0.70 of its strength at its base) and under 5 cm of debris
# (0.86); under 30 cm (1.25) it fails. The debris (phi = 40 deg, drained) rests on the bed
# by its own friction. Test: tests/physics/erosion_by_stress_test.cpp; the debris depth is
# the second box's max z (--set geometry.2.box.max=[0.2,0.42] for 30 cm).
name: loaded_bed_slope_2d
description: dry bed on a 31 degree infinite slope under a debris layer at rest
dimension: 2
dp: 0.01
domain: {min: [0, -0.05], max: [0.2, 0.6], periodic: [true, false]}
gravity: [5.0525, -8.4088]          # 9.81 (sin 31, -cos 31)
materials:
  debris:
    density: 1650
    sound_speed: 30
    rheology: hbp
    viscosity: 0.02
    m: 100
    n: 1
    yield: {criterion: mohr_coulomb, phi: 40, cohesion: 0}
    mu_max: 10000                   # stiff enough to carry its weight's shear to the bed within 0.02 s
  bed:
    density: 1650
    sound_speed: 30
    rheology: hbp
    viscosity: 0.02
    m: 100
    n: 1
    yield: {criterion: drucker_prager, phi: 15, cohesion: 725}
    mu_max: 1000
    sediment: {saturation: 0}
time:
  end: 0.3
  output_interval: 0.1
numerics:
  cfl: 0.2
  integrator: symplectic
  viscosity: {model: laminar}
  boundary: extrapolated
  expected_max_speed: 3
walls:
  slip: coulomb
  friction_angle: 40
phase_change:
  criterion: stress
  failure_time: 0.04
diagnostics:
  bed_cell: 0.05
geometry:
  - box: {min: [0, -0.03], max: [0.2, 0]}
    kind: boundary
    material: bed
  - box: {min: [0, 0], max: [0.2, 0.12]}
    kind: sediment
    material: bed
  - box: {min: [0, 0.12], max: [0.2, 0.17]}
    kind: fluid
    material: debris
