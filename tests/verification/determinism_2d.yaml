# V12: a loaded 2-D block whose files must not depend on the thread count.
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
boundaries:
  - face: top
    traction: {x: {function: ramp_hold, value: 5.0e5, ramp_time: 2.0e-5}, y: {function: ramp_hold, value: 1.0e6, ramp_time: 2.0e-5}}
  - face: bottom
    displacement: {x: 0, y: 0}
initial:
  - angular_velocity: 2.0
time: {end: 1.0e-4}
output:
  every: 25
  series_every: 5
  fields: [displacement, velocity, micro_rotation, angular_velocity, stress, couple_stress, strain, strain_energy_density, volume, boundary_layer]
