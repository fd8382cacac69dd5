# expect: failure_time_without_stress.yaml:7: phase_change.failure_time: only used with criterion: stress or rate
dimension: 2
dp: 0.01
materials: {water: {density: 1000}}
time: {end: 0.1, output_interval: 0.01}
phase_change:
  failure_time: 0.02
geometry:
  - box: {min: [0, -0.03], max: [0.3, 0]}
    kind: boundary
    material: water
  - box: {min: [0, 0], max: [0.3, 0.1]}
    kind: fluid
    material: water
