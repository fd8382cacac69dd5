# expect: insitu_colour_range.yaml:14: insitu.ranges.lambda: expected \[low, high\] with low < high
dimension: 2
dp: 0.01
materials:
  water: {density: 1000}
time: {end: 0.1, output_interval: 0.01}
geometry:
  - box: {min: [0, 0], max: [0.1, 0.1]}
    kind: fluid
    material: water
insitu:
  pipelines: [pore_pressure_ratio]
  ranges:
    lambda: [1, 0]
