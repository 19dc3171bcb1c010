# V11 on the large block (scripts/validate-hydraulic-fracture.sh, docs/hydraulic-fracture.md):
# kgd_toughness.yaml in a 6 x 8 m block, the crack at mid-height. The 3 x 4 m block's fixed faces
# raise the wellbore pressure by 25 points of the K vertex's; here they move it by less than 5 %
# (the 12 x 16 m block, docs/hydraulic-fracture.md).
name: kgd-toughness-large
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
fluid:
  water: {density: 1000.0, viscosity: 1.0e-3, bulk_modulus: 2.2e9}
  bulk_water: false
  retention: {model: saturated}
  order: fluid_first
  crack_compliance: auto
  injection: {at: [0.0, 4.0], rate: 1.6666667e-6}
fracture:
  energy_release_rate: 100.0
  precracks:
    - {from: [-0.45, 4.0], to: [0.45, 4.0]}  # mirrored across the symmetry face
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
  probes: {wellbore: [0.0, 4.0]}
