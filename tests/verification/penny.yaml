# The penny crack (validation.md, docs/hydraulic-fracture.md): a radial toughness-dominated hydraulic
# fracture, one octant of it. The crack plane z = 0 and the planes x = 0, y = 0 are symmetry faces,
# water is injected at their corner at 1/8 of the fracture's rate Q0 = 2.84e-5 m^3/s (the series'
# radial_k_* columns are the radial K vertex of Q0), the far faces are free. V11's rock and water in a
# dry skeleton (bulk_water: false: the impermeable elastic rock of the vertex), a pre-crack of radius
# 3 horizons; by 64 s the vertex's radius is 2.1 m (7 horizons). K_m = 3.7 at 8 s, 4.7 at 64 s
# (the K vertex for K_m > 3.5). The crack-compliance estimate times sqrt(2): it takes the octant's
# one row of fracture spaces for two, and so gives the same beta as the quarter model and V11's
# wing (docs/hydraulic-fracture.md). tests/verification/penny.sh, in make validate (about 30 min).
name: penny
dimension: 3
domain:
  box: {min: [0.0, 0.0, 0.0], max: [4.2, 4.2, 4.2]}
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
  injection: {at: [0.0, 0.0, 0.0], rate: 3.545e-6}
fracture:
  energy_release_rate: 100.0
  crack_width: normal  # (49'): the fracture spaces hold the whole opening (with (49): radius +20 %)
  precracks:
    - {centre: [0.0, 0.0, 0.0], normal: [0, 0, 1], radius: 0.93}
boundaries:
  - {face: left, symmetry: true}
  - {face: bottom, symmetry: true}
  - {face: back, symmetry: true}
time:
  end: 64.0
  step: 0.05
  quasi_static: {}
output:
  times: [16.0, 32.0, 64.0]
  series_every: 20
  fields: [displacement, damage, fractured, crack_width, fracture_pressure]
  probes: {wellbore: [0.0, 0.0, 0.0]}
