# Two blocks of one material side by side, moving apart at 0.5 m/s each, no gravity, no
# walls (tests/physics/tension_cutoff_test.cpp): the stretching contact goes into
# tension, which pulls the blocks back unless materials.grain.tension_cutoff is set.
name: two_blocks_apart_2d
description: two blocks pulled apart (tension)
dimension: 2
dp: 0.01
gravity: [0, 0]
domain: {min: [-1, -1], max: [1, 1]}
materials:
  grain:
    density: 1000
    sound_speed: 10
    viscosity: 1.0e-6
time:
  end: 0.03
  output_interval: 0.01
numerics:
  cfl: 0.2
  viscosity: {model: artificial, alpha: 0.01}   # acts on approaching pairs only: none here
geometry:
  - box: {min: [-0.1, 0], max: [0, 0.1]}
    kind: fluid
    material: grain
    velocity: [-0.5, 0]
  - box: {min: [0, 0], max: [0.1, 0.1]}
    kind: fluid
    material: grain
    velocity: [0.5, 0]
