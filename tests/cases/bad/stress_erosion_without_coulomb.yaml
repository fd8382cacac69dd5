# expect: stress_erosion_without_coulomb.yaml:7: phase_change.criterion: stress needs walls.slip: coulomb
dimension: 2
dp: 0.01
materials: {water: {density: 1000}}
time: {end: 0.1, output_interval: 0.01}
phase_change:
  criterion: stress
geometry:
  - box: {min: [0, -0.03], max: [0.3, 0]}
    kind: boundary
    material: water
  - box: {min: [0, 0], max: [0.3, 0.1]}
    kind: fluid
    material: water
