# Multi-phase benchmark, 3-D: the dam-break tank of dam_break_3d_bench.yaml with a 5 cm
# wet sediment bed over its floor and an HBP debris column; Table 1 materials. The
# symplectic scheme, as in the 2-D case (Verlet is unstable with mu_max = 1000 Pa s).
name: multiphase_3d_bench
dimension: 3
dp: 0.0165
gravity: [0, 0, -9.81]
materials:
  debris:
    density: 1650
    sound_speed: 34.31
    rheology: hbp
    viscosity: 0.02
    m: 100
    yield: {criterion: mohr_coulomb, phi: 40}
    mu_max: 1000
  bed:
    density: 1650
    sound_speed: 34.31
    rheology: hbp
    viscosity: 0.02
    m: 100
    yield: {criterion: drucker_prager, phi: 40, cohesion: 1}
    mu_max: 1000
    sediment: {saturation: 1, saturated_density: 1750}
time: {end: 10.0, output_interval: 10.0}
numerics:
  integrator: symplectic
  cfl: 0.2
  coefh: 1.0
  viscosity: {model: artificial, alpha: 0.01}
  density_diffusion: {model: molteni, delta: 0.1}
output: {vtk: false, diagnostics: false}
geometry:
  - tank: {min: [0, 0, 0], max: [1.6, 0.67, 0.4], layers: 3}
    material: debris
  - box: {min: [0, 0, 0], max: [1.6, 0.67, 0.05]}
    kind: sediment
    material: bed
  - box: {min: [0, 0, 0.05], max: [0.4, 0.67, 0.3]}
    kind: fluid
    material: debris
