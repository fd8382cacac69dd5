# The 2-D multi-phase benchmark (multiphase_2d_bench.yaml) with Newtonian materials: its tank,
# its 5 cm floor layer (here fluid) and its column, the same particles, so that the
# viscoplastic step is compared with the Newtonian step of the very same particles (the
# dam break of about the same count moves fewer of its particles; bench/run.sh prints both
# ratios)
name: multiphase_2d_newtonian_bench
dimension: 2
dp: 0.00222
gravity: [0, -9.81]
materials:
  debris:
    density: 1650
    sound_speed: 34.31
time: {end: 10.0, output_interval: 10.0}
numerics:
  integrator: symplectic
  cfl: 0.2
  coefh: 1.0
  viscosity: {model: artificial, alpha: 0.01}
  density_diffusion: {model: molteni, delta: 0.1}
output: {vtk: false, diagnostics: false}
geometry:
  - tank: {min: [0, 0], max: [1.61, 0.8], layers: 3}
    material: debris
  - box: {min: [0, 0], max: [1.61, 0.05]}
    kind: fluid
    material: debris
  - box: {min: [0, 0.05], max: [0.6, 0.3]}
    kind: fluid
    material: debris
