# How deep a loaded wet bed fails: a 30 cm bed of cohesionless sediment (phi' = 40 deg)
# on a 31 degree infinite slope (periodic along x, bed-aligned coordinates) under 15 cm of
# debris at rest. The bed's pore water takes the share B of the load (undrained loading,
# docs/model.md "Erosion"): B = S (c_w/c_s)^2 rho_w / rho_0 = 1000/1650 = 0.606 here. On
# the bed-parallel plane at depth d the shear is g sin31 (rho_d h_d + rho_b d) and the
# effective normal stress g cos31 (rho_d h_d (1 - B) + rho_b d), so with the Drucker-
# Prager a = 0.9447 (k = 0) the bed fails above
#   d* = rho_d h_d (sin31 - a (1 - B) cos31) / (rho_b (a cos31 - sin31)) = 0.0998 m
# (0.1996 m under 30 cm of debris; none for B < 1 - tan31 / a = 0.364).
# The 3-D twin of cases/bed_failure_depth_2d.yaml (periodic along x and y), at dp 0.02:
# the same d* = 0.0998 m. Test: tests/physics/erosion_by_stress_test.cpp.
name: bed_failure_depth_3d
description: wet bed on a 31 degree infinite slope failing to a depth under a debris layer, 3-D
dimension: 3
dp: 0.02
domain: {min: [0, 0, -0.08], max: [0.24, 0.24, 0.8], periodic: [true, true, false]}
gravity: [5.0525, 0, -8.4088]       # 9.81 (sin 31, 0, -cos 31)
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
    yield: {criterion: drucker_prager, phi: 40, cohesion: 0}
    mu_max: 1000
    sediment: {saturation: 1}       # pore water with the bed's sound speed: B = rho_w / rho_0
time:
  end: 0.07
  output_interval: 0.05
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
  failure_time: 0.02
diagnostics:
  bed_cell: 0.12
geometry:
  - box: {min: [0, 0, -0.06], max: [0.24, 0.24, 0]}
    kind: boundary
    material: bed
  - box: {min: [0, 0, 0], max: [0.24, 0.24, 0.3]}
    kind: sediment
    material: bed
  - box: {min: [0, 0, 0.3], max: [0.24, 0.24, 0.45]}
    kind: fluid
    material: debris
