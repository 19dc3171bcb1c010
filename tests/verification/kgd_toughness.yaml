# V11 (validation.md): a small toughness-dominated KGD hydraulic fracture. One wing: the left face
# is the symmetry plane (u_x = 0, no flow); water is injected at the mouth of a pre-crack of 3
# horizons a wing at q (the full fracture's Q0 = 2q); Example 1's rock and water (dimensionless
# toughness 5.5) in a dry skeleton (bulk_water: false: an impermeable elastic rock, no leak-off,
# as KGD assumes). The crack must grow from 0.45 m to about 1 m along the K vertex
# (tests/verification/kgd_toughness.sh; the 6 x 8 m block: kgd_toughness_large.yaml).
name: kgd-toughness
dimension: 2
domain:
  box: {min: [0.0, 0.0], max: [3.0, 4.0]}
  spacing: 0.05
horizon: {factor: 3}
material:
  bulk_modulus: 1.42e10
  shear_modulus: 1.13e10
  cosserat_shear_modulus: 5.0e9
  cosserat_length: 0.15
  solid_density: 1800.0
  porosity: 0.19
fluid:
  water: {density: 1000.0, viscosity: 1.0e-3, bulk_modulus: 2.2e9}
  bulk_water: false
  retention: {model: saturated}
  order: fluid_first
  crack_compliance: auto
  injection: {at: [0.0, 2.0], rate: 1.6666667e-6}
fracture:
  energy_release_rate: 100.0
  precracks:
    - {from: [-0.45, 2.0], to: [0.45, 2.0]}  # mirrored across the symmetry face
boundaries:
  - {face: left, symmetry: true}
  - {face: right, displacement: {x: 0, y: 0}}
  - {face: top, displacement: {y: 0}}
  - {face: bottom, displacement: {y: 0}}
time:
  end: 64.0
  step: 4.0e-3
  quasi_static: {}
output:
  times: [64.0]
  series_every: 200
  fields: [displacement, damage, fractured, crack_width, pore_pressure, fracture_pressure]
  probes: {wellbore: [0.0, 2.0]}
