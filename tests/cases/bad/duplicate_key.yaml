# expect: duplicate_key.yaml:9: numerics.cfl: duplicate key \(first given at line 8
dimension: 2
dp: 0.01
materials:
  water: {density: 1000}
time: {end: 0.1, output_interval: 0.01}
numerics:
  cfl: 0.2
  cfl: 0.3
geometry:
  - tank: {min: [0, 0], max: [0.2, 0.2]}
  - box: {min: [0, 0], max: [0.1, 0.1]}
    kind: fluid
    material: water
