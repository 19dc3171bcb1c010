# A small 2-D run whose snapshots the VTK reader test reads back.
dimension: 2
domain:
  box: {min: [0, 0], max: [0.1, 0.06]}
  spacing: 0.005
horizon: {factor: 3}
material:
  youngs_modulus: 5.0e9
  poissons_ratio: 0.2
  cosserat_shear_modulus: 1.0e9
  solid_density: 2000     # (1 - 0.2) * 2000 = 1600 kg/m^3, passed to the reader script
  porosity: 0.2
boundaries:
  - face: left
    velocity: {x: {function: half_sine, amplitude: 1.0, duration: 2.0e-5}}
time: {end: 4.0e-5}
output:
  every: 5
  series_every: 5
  fields: [displacement, velocity, micro_rotation, stress, strain_energy_density, volume, boundary_layer]
