# Multi-phase benchmark, 2-D: the dam-break tank of dam_break_2d_bench.yaml with a
# 5 cm wet sediment bed (Drucker-Prager, softened) over its floor and an HBP debris
# column (Mohr-Coulomb) in place of the water; the paper's Table 1 materials.
# About the particle count of the Newtonian benchmark. The symplectic scheme: with
# mu_max = 1000 Pa s, Verlet's leapfrog of the viscous term is unstable (a debris particle
# passes 10 times sqrt(2 g H) within 30 steps); bench/run.sh times the Newtonian case on
# the same scheme for the ratio.
name: multiphase_2d_bench
dimension: 2
dp: 0.00222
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
  - tank: {min: [0, 0], max: [1.61, 0.8], layers: 3}
    material: debris
  - box: {min: [0, 0], max: [1.61, 0.05]}
    kind: sediment
    material: bed
  - box: {min: [0, 0.05], max: [0.6, 0.3]}
    kind: fluid
    material: debris
