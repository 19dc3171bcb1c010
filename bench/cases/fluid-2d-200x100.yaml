# Benchmark: the dry 2-D block of dry-2d-200x100.yaml with the pore water of Examples 3-4
# (unsaturated at -50 kPa, no pressure faces: sealed), same grid, same 400 steps.
dimension: 2
domain: {box: {min: [0, 0], max: [1.0, 0.5]}, spacing: 0.005}
horizon: {factor: 3}
material: {youngs_modulus: 5.0e9, poissons_ratio: 0.2, cosserat_shear_modulus: 1.0e9, solid_density: 2000, porosity: 0.2}
fluid:
  water: {viscosity: 0.1}
  hydraulic_conductivity: 1.0e-8
  retention: {air_entry_pressure: 5.0e5, n: 1.8}
initial:
  - velocity: [0.1, 0.05]
    angular_velocity: 1.0
    pressure: -5.0e4
    effective_stress: zero_total_stress
time: {end: 4.0e-5, step: 1.0e-7}
output: {every: 100000, series_every: 100000, fields: [displacement]}
