# expect: insitu_window.yaml:13: insitu.window: expected \[metres behind, metres ahead of the front\], not negative, not both 0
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
  pipelines: [yielded_phase]
  window: [-20, 5]
