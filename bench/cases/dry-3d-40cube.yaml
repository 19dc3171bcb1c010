# Benchmark: dry micropolar block, 40^3 points, horizon 3 spacings, 20 steps.
dimension: 3
domain: {box: {min: [0, 0, 0], max: [0.2, 0.2, 0.2]}, spacing: 0.005}
horizon: {factor: 3}
material: {youngs_modulus: 5.0e9, poissons_ratio: 0.2, cosserat_shear_modulus: 1.0e9, solid_density: 2000, porosity: 0.2}
initial:
  - velocity: [0.1, 0.05, 0.02]
    angular_velocity: [1.0, 0.5, 0.2]
time: {end: 2.0e-6, step: 1.0e-7}
output: {every: 100000, series_every: 100000, fields: [displacement]}
