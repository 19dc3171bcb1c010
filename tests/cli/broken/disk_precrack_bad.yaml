# A disk pre-crack with a negative radius and a zero normal.
# expect: fracture.precracks[0].radius fracture.precracks[0].normal
name: penny-octant
dimension: 3
domain:
  box: {min: [0.0, 0.0, 0.0], max: [1.2, 1.2, 1.2]}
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
  crack_compliance: 1.4142135623730951
  injection: {at: [0.0, 0.0, 0.0], rate: 3.0e-6}
fracture:
  energy_release_rate: 100.0
  precracks:
    - {centre: [0.0, 0.0, 0.0], normal: [0, 0, 0], radius: -0.4}
boundaries:
  - {face: left, symmetry: true}
  - {face: bottom, symmetry: true}
  - {face: back, symmetry: true}
time:
  end: 0.8
  step: 1.6e-2
  quasi_static: {}
output:
  times: [0.8]
  series_every: 5
  fields: [displacement, damage]
  probes: {wellbore: [0.0, 0.0, 0.0]}
