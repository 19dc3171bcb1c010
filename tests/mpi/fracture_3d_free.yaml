# Issue 15: a dry 3-D crack without mirrors, whose files must not depend on the process count. The
# pre-cracked block of fracture_3d.yaml pulled apart with no symmetry face: the steps between
# series rows share only the ghosts' deformation (Skeleton::deform), with no mirror copy after
# it, and every series row, snapshot and checkpoint gathers the rest.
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
fracture:
  energy_release_rate: 20
  contact: true
  precracks:
    - {origin: [-0.001, 0.02, -0.001], edge_a: [0.021, 0.0, 0.0], edge_b: [0.0, 0.0, 0.02]}
boundaries:
  - face: top
    traction: {y: {function: ramp_hold, value: 2.5e6, ramp_time: 2.0e-5}}
  - face: bottom
    traction: {y: {function: ramp_hold, value: -2.5e6, ramp_time: 2.0e-5}}
time: {end: 8.0e-5}
output:
  every: 40
  series_every: 7
  fields: [displacement, velocity, micro_rotation, stress, couple_stress, strain, damage, fractured, crack_width, bond_work_ratio]
