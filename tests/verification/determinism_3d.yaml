# V12: a loaded 3-D block whose files must not depend on the thread count.
dimension: 3
domain:
  box: {min: [0, 0, 0], max: [0.06, 0.04, 0.04]}
  spacing: 0.004
horizon: {factor: 3}
material:
  bulk_modulus: 2.8e9
  shear_modulus: 2.1e9
  cosserat_shear_modulus: 1.0e9
  solid_density: 2000
  porosity: 0.2
boundaries:
  - face: front
    traction: {z: {function: ramp_hold, value: 1.0e6, ramp_time: 2.0e-5}}
  - face: back
    velocity: {x: {function: half_sine, amplitude: 0.5, duration: 2.0e-5}}
time: {end: 6.0e-5}
output:
  every: 20
  fields: [displacement, velocity, micro_rotation, stress, couple_stress, strain_energy_density]
