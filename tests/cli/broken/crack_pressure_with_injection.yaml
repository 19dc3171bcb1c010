# A prescribed crack pressure has no flow to inject into or to couple with the skeleton.
# expect: fluid.crack_pressure
dimension: 2
domain: {box: {min: [0, 0], max: [0.2, 0.1]}, spacing: 0.005}
horizon: {factor: 3}
material: {youngs_modulus: 2.0e10, poissons_ratio: 0.2, cosserat_shear_modulus: 5.0e9, solid_density: 1800, porosity: 0.19}
fluid:
  bulk_water: false
  retention: {model: saturated}
  crack_compliance: auto
  injection: {at: [0.0, 0.05], rate: 0.002, radius: 0.012}
  crack_pressure: 1.0e6
fracture:
  energy_release_rate: 100.0
  precracks:
    - {from: [0.0, 0.05], to: [0.05, 0.05]}
time: {end: 1.0, step: 1.0e-3, quasi_static: {}}
