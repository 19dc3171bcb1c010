# Injection with the dynamic skeleton: refused (a pressurised crack then gains energy the
# injection never put in; docs/hydraulic-fracture.md).
# expect: fluid.injection
dimension: 2
domain: {box: {min: [0, 0], max: [0.2, 0.1]}, spacing: 0.005}
horizon: {factor: 3}
material: {youngs_modulus: 2.0e10, poissons_ratio: 0.2, cosserat_shear_modulus: 5.0e9, solid_density: 1800, porosity: 0.19}
fluid:
  hydraulic_conductivity: 8.0e-9
  retention: {model: saturated}
  crack_compliance: auto
  injection: {at: [0.0, 0.05], rate: 0.002, radius: 0.012}
fracture:
  energy_release_rate: 100
  precracks:
    - {from: [-0.01, 0.05], to: [0.05, 0.05]}
time: {end: 2.0e-4}
