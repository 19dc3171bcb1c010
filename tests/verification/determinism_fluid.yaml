# V12 with pore water and fracture: a pre-cracked unsaturated block pulled apart, a pressure face,
# a symmetry face; its files must not depend on the thread count.
dimension: 2
domain:
  box: {min: [0, 0], max: [0.2, 0.1]}
  spacing: 0.0025
horizon: {factor: 3}
material:
  youngs_modulus: 5.0e9
  poissons_ratio: 0.2
  cosserat_shear_modulus: 1.0e9
  solid_density: 2000
  porosity: 0.2
fluid:
  water: {viscosity: 0.1}
  hydraulic_conductivity: 1.0e-7
  retention: {air_entry_pressure: 5.0e5, n: 1.8}
fracture:
  energy_release_rate: 50
  precracks:
    - {from: [-0.01, 0.05], to: [0.08, 0.05]}
initial:
  - {pressure: -5.0e4, fracture_pressure: -1.0e5, effective_stress: zero_total_stress}
boundaries:
  - face: top
    traction: {y: {function: ramp_hold, value: 4.0e6, ramp_time: 2.0e-5}}
    pressure: 0
  - face: bottom
    traction: {y: {function: ramp_hold, value: -4.0e6, ramp_time: 2.0e-5}}
  - {face: right, symmetry: true}
time: {end: 1.5e-4}
output:
  every: 30
  series_every: 5
  fields: [displacement, damage, fractured, crack_width, pore_pressure, fracture_pressure, saturation]
  probes: {ahead: [0.12, 0.05]}
