# Issue 15: fracture_3d.yaml without fracture: the force pass's split sums (ForceSums::split) with
# a symmetry face's mirrors, whose files must not depend on the process count.
dimension: 3
domain:
  box: {min: [0, 0, 0], max: [0.06, 0.04, 0.016]}
  spacing: 0.002
horizon: {factor: 3}
material:
  youngs_modulus: 5.0e9
  poissons_ratio: 0.2
  cosserat_shear_modulus: 1.0e9
  solid_density: 2000
  porosity: 0.2
boundaries:
  - face: top
    traction: {y: {function: ramp_hold, value: 2.5e6, ramp_time: 2.0e-5}}
  - face: bottom
    traction: {y: {function: ramp_hold, value: -2.5e6, ramp_time: 2.0e-5}}
  - {face: back, symmetry: true}
time: {end: 8.0e-5}
output:
  every: 40
  series_every: 5
  fields: [displacement, velocity, micro_rotation, stress, couple_stress]
