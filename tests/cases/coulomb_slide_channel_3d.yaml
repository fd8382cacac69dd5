# The layer of cases/coulomb_slide_2d.yaml (0.2 m of debris on a 31 degree infinite
# slope, a Coulomb bed at phi_bed = 20 deg) in a channel 0.2 m wide with side walls
# (tests/physics/basal_friction_test.cpp). Smooth side walls (side_walls: smooth) take no
# friction: the layer slides at a = g (sin 31 - cos 31 tan phi_bed), 1.99 m/s^2, as on the
# unbounded bed. Rough side walls (side_walls: rough) take the bed's friction under the
# layer's lateral pressure, which is hydrostatic: rho g cos 31 h^2 / 2 per side and unit
# length against rho g cos 31 h w on the floor, so the friction is (1 + h / w) = 2 times
# the floor's, g cos 31 tan 20 (1 + h/w) = 6.1 m/s^2 > g sin 31 = 5.05: they hold the layer.
name: coulomb_slide_channel_3d
description: debris layer sliding on a Coulomb bed between side walls, 31 degree infinite slope
dimension: 3
dp: 0.04
domain: {min: [0, -0.3, -0.2], max: [0.48, 0.3, 0.4], periodic: [true, false, false]}
gravity: [5.0525, 0.0, -8.4088]          # 9.81 (sin 31, 0, -cos 31)
materials:
  debris:
    density: 1650
    viscosity: 1.0                  # m^2/s: viscous enough to slide as a near-rigid block
time:
  end: 0.5
  output_interval: 0.1
numerics:
  cfl: 0.2
  integrator: symplectic
  viscosity: {model: laminar}
  boundary: extrapolated
  expected_max_speed: 2
walls:
  slip: coulomb
  friction_angle: 20
  slip_speed: 0.01
geometry:
  - channel: {length: 0.48, width: 0.2, wall_height: 0.28, layers: 3, side_walls: smooth}
    material: debris
  - box: {min: [0, -0.1, 0], max: [0.48, 0.1, 0.2]}
    kind: fluid
    material: debris
