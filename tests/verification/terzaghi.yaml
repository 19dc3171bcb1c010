# V8: Terzaghi consolidation of a saturated column, 1 m tall, drained at the top, on an
# impermeable base. Symmetry layers on the sides and the base make it one-dimensional (the
# column is a slice of a wide layer) and the base a no-flow plane. The load ramps over 0.02 s,
# long against the column's wave period (1.3 ms) and short against its consolidation time
# H^2 / c_v = 1 s. tests/verification/check_terzaghi.py compares with the series solution.
name: terzaghi
dimension: 2
domain: {box: {min: [0, 0], max: [0.05, 1.0]}, points: [3, 60]}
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
  - face: top
    traction: {y: {function: ramp_hold, value: -1.0e6, ramp_time: 0.02}}
    pressure: 0
time: {end: 0.5}
output:
  times: [0.05, 0.2, 0.5]
  fields: [displacement, pore_pressure]
  series_every: 1000
  probes: {base: [0.025, 0.008], middle: [0.025, 0.5]}
