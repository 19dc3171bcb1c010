# The implicit bulk step in 3-D (issue 17, bench/run.sh WHOLE=1): implicit-column.yaml's column
# as a 3-D block, 0.1 x 0.1 x 0.6 m, 10 x 10 x 60 points (horizon 3 spacings: a row of the
# operator reaches two horizons, about 900 unknowns), 5 steps; run with fluid.bulk_solver direct
# (sparse LU) and iterative (BiCGSTAB with an incomplete LU) to compare their cost per step.
name: implicit-column-3d
dimension: 3
domain: {box: {min: [0, 0, 0], max: [0.1, 0.1, 0.6]}, points: [10, 10, 60]}
horizon: {factor: 3}
material: {youngs_modulus: 5.0e8, poissons_ratio: 0.25, solid_density: 2000, porosity: 0.4}
fluid:
  permeability: 1.0e-12
  retention: {model: van_genuchten, air_entry_pressure: 2.0e4, n: 1.6}
  bulk_flow: implicit
  bulk_solver: iterative  # the default in 3-D (auto)
initial:
  - {pressure: -5.0e4, effective_stress: zero_total_stress}
boundaries:
  - {face: bottom, symmetry: true}
  - {face: left, symmetry: true}
  - {face: right, symmetry: true}
  - {face: front, symmetry: true}
  - {face: back, symmetry: true}
  - {face: top, pressure: -1.0e4}
time:
  end: 0.5
  step: 0.1
  quasi_static: {}
output: {times: [0.5], series_every: 1}
