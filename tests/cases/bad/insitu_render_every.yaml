# expect: insitu_render_every.yaml:13: insitu.render_every: must be >= 1 \(got 0\)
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
  render_every: 0
