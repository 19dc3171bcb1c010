# The twin of penny_octant.yaml: the same quarter of a penny crack with both halves of the crack
# plane in the body (z from -1.2 m), twice the octant's rate (penny_symmetry.sh).
name: penny-quarter
dimension: 3
domain:
  box: {min: [0.0, 0.0, -1.2], max: [1.2, 1.2, 1.2]}
  spacing: 0.1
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
  injection: {at: [0.0, 0.0, 0.0], rate: 6.0e-6}
fracture:
  energy_release_rate: 100.0
  precracks:
    - {centre: [0.0, 0.0, 0.0], normal: [0, 0, 1], radius: 0.43}
boundaries:
  - {face: left, symmetry: true}
  - {face: bottom, symmetry: true}
time:
  end: 0.8
  step: 1.6e-2
  quasi_static: {}
output:
  times: [0.8]
  series_every: 5
  fields: [displacement, damage]
  probes: {wellbore: [0.0, 0.0, 0.0]}
