# The opening of a pressurised Griffith crack against Sneddon's ellipse (docs/hydraulic-fracture.md,
# "Breakdown"): V11's rock and grid, a 0.9 m crack (half-length 3 delta) at mid-height of a 6 x 8 m
# block (the left face its symmetry plane; the faces' effect on the opening under 2 %), a dry
# skeleton, the crack pressure ramped to 1 MPa over 4 s (below breakdown, 1.40 MPa) with the
# quasi-static solid. The stabilization is G = 0.1: at the default 0.5 its springs stiffen the
# crack by 9-11 % (docs/hydraulic-fracture.md). tests/verification/griffith_sneddon.sh.
name: griffith-sneddon
dimension: 2
domain:
  box: {min: [0.0, 0.0], max: [6.0, 8.0]}
  spacing: 0.05
horizon: {factor: 3}
material:
  bulk_modulus: 1.42e10
  shear_modulus: 1.13e10
  cosserat_shear_modulus: 5.0e9
  cosserat_length: 0.15
  solid_density: 1800.0
  porosity: 0.19
  stabilization: 0.1
fluid:
  bulk_water: false
  retention: {model: saturated}
  crack_pressure: {function: ramp_hold, value: 1.0e6, ramp_time: 4.0}
fracture:
  energy_release_rate: 100.0
  precracks:
    - {from: [-0.45, 4.0], to: [0.45, 4.0]}
boundaries:
  - {face: left, symmetry: true}
time:
  end: 4.0
  step: 4.0e-3
  quasi_static: {}
output:
  times: [4.0]
  series_every: 50
  fields: [displacement, damage]
