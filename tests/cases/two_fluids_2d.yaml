# Two Newtonian fluids of different viscosity and sound speed collapsing in a tank: the
# force pass's multi-material paths (physics/force_pass_test.cpp).
name: two_fluids_2d
dimension: 2
dp: 0.005
gravity: [0, -9.81]
materials:
  water:
    density: 1000
    viscosity: 1.0e-3
  oil:
    density: 900
    viscosity: 1.0e-2
    sound_speed: 40
time:
  end: 0.1
  output_interval: 0.05
numerics:
  cfl: 0.2
  coefh: 1.0
  viscosity: {model: laminar}
  density_diffusion: {model: fourtakas, delta: 0.1}
geometry:
  - tank: {min: [0, 0], max: [0.584, 0.438], layers: 3}
  - box: {min: [0, 0], max: [0.146, 0.292]}
    kind: fluid
    material: water
  - box: {min: [0.146, 0], max: [0.25, 0.15]}
    kind: fluid
    material: oil
