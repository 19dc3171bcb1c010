# A dry bulk (bulk_water: false) has no permeability to give, and no bulk pressure to start from.
# expect: fluid.hydraulic_conductivity fluid.bulk_water
dimension: 2
domain: {box: {min: [0, 0], max: [0.2, 0.1]}, spacing: 0.005}
horizon: {factor: 3}
material: {youngs_modulus: 2.0e10, poissons_ratio: 0.2, cosserat_shear_modulus: 5.0e9, solid_density: 1800, porosity: 0.19}
fluid:
  bulk_water: false
  hydraulic_conductivity: 8.0e-9
  retention: {model: saturated}
fracture:
  energy_release_rate: 100.0
  precracks:
    - {from: [0.0, 0.05], to: [0.05, 0.05]}
initial:
  - {pressure: 1.0e5}
time: {end: 1.0e-4}
