# A short 2-D run with all four shipped pipelines (tests/insitu/): a debris surge over a
# wet bed strip, 0.3 s, the pipelines every 0.1 s (as the solver's CSV), 640 x 240 images;
# the side views' window 1.5 m behind to 0.5 m ahead of the front, heights x 1.5
# (tests/insitu/check_images.py relies on these).
name: insitu_2d
dimension: 2
dp: 0.02
domain: {min: [-0.2, -0.2], max: [5.0, 1.5]}
gravity: [5.0525, -8.4088]
materials:
  debris:
    density: 1650
    rheology: hbp
    viscosity: 0.02
    m: 100
    yield: {criterion: mohr_coulomb, phi: 20}
    mu_max: 1000
  bed:
    density: 1650
    rheology: hbp
    viscosity: 0.02
    m: 100
    yield: {criterion: drucker_prager, phi: 40, cohesion: 1}
    mu_max: 10000
    sediment: {saturation: 1, saturated_density: 1750}
time: {end: 0.3, output_interval: 0.1}
numerics:
  integrator: symplectic
  expected_max_speed: 6
  viscosity: {model: laminar}
diagnostics:
  gauges: [1.5, 2.5]
insitu:
  pipelines: [erosion_depth, pore_pressure_ratio, yielded_phase, extracts]
  every: 0.1
  image_size: [640, 240]
  particle_extract_every: 2
  window: [1.5, 0.5]
  vertical_exaggeration: 1.5
  ranges: {erosion_depth: [-0.05, 0.12], lambda: [0, 1]}
geometry:
  - box: {min: [-0.1, -0.06], max: [4.5, 0]}
    kind: boundary
    material: bed
  - box: {min: [0, 0], max: [0.8, 0.3]}
    kind: fluid
    material: debris
    velocity: [3, 0]
  - box: {min: [1.0, 0], max: [3.0, 0.12]}
    kind: sediment
    material: bed
