# A saturated column (V8's, 20 rows): tests/cli/unstable_run_stops.sh drives it above the coupled
# step's limit (tests/verification/test_coupled_stability.cpp: about 3.1 x the skeleton's bound).
dimension: 2
domain: {box: {min: [0, 0], max: [0.15, 1.0]}, points: [3, 20]}
horizon: {factor: 3}
material: {youngs_modulus: 5.0e9, poissons_ratio: 0.2, solid_density: 2000, porosity: 0.2}
fluid:
  water: {density: 1000, viscosity: 1.0e-3, bulk_modulus: 2.2e9}
  permeability: 2.7e-13
  retention: {model: saturated}
boundaries:
  - {face: bottom, symmetry: true}
  - {face: left, symmetry: true}
  - {face: right, symmetry: true}
  - {face: top, traction: {y: -1.0e6}, pressure: 0}
time: {end: 1.0e-2}
output: {every: 1000, series_every: 100}
