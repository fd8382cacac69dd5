# A debris layer at rest on a floor, for the flume gauges (tests/physics/gauge_test.cpp):
# 0.4 m of the gate release's debris (2076 kg/m^3, a constant pore-pressure ratio of 0.95
# here; the test also turns on the evolving pore pressure) in a 4 m tank, the gauge 1 m
# wide at its centre. Its basal normal stress is the layer's weight, rho g H = 8147 Pa,
# and its basal pore pressure the ratio times that.
name: gauge_layer_2d
dimension: 2
dp: 0.05
gravity: [0.0, -9.81]
materials:
  debris:
    density: 2076
    rheology: hbp
    viscosity: 0.02
    m: 100
    n: 1
    yield: {criterion: mohr_coulomb, phi: 40, cohesion: 0, pore_pressure_ratio: 0.95}
    mu_max: 2000
time:
  end: 0.02
  output_interval: 0.01
numerics:
  cfl: 0.2
  integrator: symplectic
  expected_max_speed: 3
  viscosity: {model: laminar}
  boundary: extrapolated
diagnostics:
  gauges: [2.0]
  gauge_width: 1.0
geometry:
  - tank: {min: [0, 0], max: [4.0, 0.6], layers: 3}
  - box: {min: [0, 0], max: [4.0, 0.4]}
    kind: fluid
    material: debris
