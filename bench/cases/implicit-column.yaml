# The implicit bulk step's benchmark (issue 17): a confined unsaturated column, 1 m tall, 4 x 100
# points, van Genuchten pores at -50 kPa drained to -10 kPa at the top, the bulk flow implicit
# (its operator re-assembled and re-factorised every step: the storage and mobilities change),
# the quasi-static solid. bench/run.sh reports the time per step.
name: implicit-column
dimension: 2
domain: {box: {min: [0, 0], max: [0.04, 1.0]}, points: [4, 100]}
horizon: {factor: 3}
material: {youngs_modulus: 5.0e8, poissons_ratio: 0.25, solid_density: 2000, porosity: 0.4}
fluid:
  permeability: 1.0e-12
  retention: {model: van_genuchten, air_entry_pressure: 2.0e4, n: 1.6}
  bulk_flow: implicit
initial:
  - {pressure: -5.0e4, effective_stress: zero_total_stress}
boundaries:
  - {face: bottom, symmetry: true}
  - {face: left, symmetry: true}
  - {face: right, symmetry: true}
  - {face: top, pressure: -1.0e4}
time:
  end: 20.0
  step: 0.1
  quasi_static: {}
output: {times: [20.0], series_every: 20}
