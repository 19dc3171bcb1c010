# Demo: a P-wave pulse through a dry micropolar plate (2-D plane strain).
# The left face's boundary layer is pushed with a half-sine velocity pulse; the other faces are
# free. Material: the shared soft rock of Examples 2-4 (docs/examples.md).
name: demo-wave-2d
description: elastic wave through a 0.4 m x 0.2 m plate
dimension: 2
domain:
  box: {min: [0.0, 0.0], max: [0.4, 0.2]}
  spacing: 0.004          # m
  thickness: 1.0          # m
horizon: {factor: 3.0}    # delta = 3 dx = 0.012 m
material:
  youngs_modulus: 5.0e9   # Pa
  poissons_ratio: 0.2
  cosserat_shear_modulus: 1.0e9   # Pa
  cosserat_length: 0.012          # m (= horizon)
  stabilization: 0.5
  solid_density: 2000.0   # kg/m^3
  porosity: 0.2
boundaries:
  - face: left
    velocity:
      x: {function: half_sine, amplitude: 0.5, duration: 4.0e-5}   # m/s, s
time:
  end: 2.4e-4             # s (the P wave crosses 0.4 m in ~2.1e-4 s)
  step: auto
  safety: 0.8
output:
  times: [4.0e-5, 8.0e-5, 1.2e-4, 1.6e-4, 2.0e-4, 2.4e-4]
  fields: [displacement, velocity, micro_rotation, stress, strain_energy_density]
  plot: {field: velocity, component: x, magnification: 200}
