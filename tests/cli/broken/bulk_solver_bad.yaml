# A bulk solver for an explicit bulk step is a mistake; an unknown solver is refused.
# expect: fluid.bulk_solver
dimension: 2
domain: {box: {min: [0, 0], max: [0.2, 0.1]}, spacing: 0.01}
horizon: {factor: 3}
material: {youngs_modulus: 2.0e10, poissons_ratio: 0.2, cosserat_shear_modulus: 5.0e9, solid_density: 1800, porosity: 0.19}
fluid:
  hydraulic_conductivity: 8.0e-9
  retention: {model: saturated}
  bulk_solver: iterative
initial:
  - {pressure: 1.0e5}
time: {end: 1.0e-4}
