# The scaling case of distributed runs (issue 15; docs/performance.md, "Distributed runs"): Example
# 2a as a 3-D plate, 1.0 x 0.4 x 0.08 m at a 2.5 mm spacing (400 x 160 x 32 = 2 048 000 points,
# 229 M directed bonds, about 10 GiB), horizon 3 spacings. Example 2a's rock, tension ramp and a
# through-thickness pre-crack from the left face to x = 0.5 m at mid-height; free faces but the
# loaded top and bottom. Not a validated result (its horizon is 7.5 mm against Example 2's 20 mm,
# so its G_cr calibration does not carry over): it is the size a cluster run starts at. 200 steps
# at the automatic step (the tension is still ramping), every output off but series.csv.
name: scaling-3d-plate
dimension: 3
domain:
  box: {min: [0.0, 0.0, 0.0], max: [1.0, 0.4, 0.08]}
  spacing: 2.5e-3
horizon: {factor: 3}
material:
  youngs_modulus: 5.0e9
  poissons_ratio: 0.2
  cosserat_shear_modulus: 1.0e9
  cosserat_length: 7.5e-3
  stabilization: 0.5
  solid_density: 2000.0
  porosity: 0.2
fracture:
  energy_release_rate: 2600.0
  critical_damage: 0.35
  precracks:
    - {origin: [-0.01, 0.2, -0.01], edge_a: [0.51, 0.0, 0.0], edge_b: [0.0, 0.0, 0.1]}
boundaries:
  - face: top
    traction: {y: {function: ramp_hold, value: 1.0e7, ramp_time: 5.0e-4}}
  - face: bottom
    traction: {y: {function: ramp_hold, value: -1.0e7, ramp_time: 5.0e-4}}
time:
  end: 1.7094e-4  # 200 steps of the automatic 8.547e-7 s
  step: auto
  safety: 0.8
output:
  every: 1000000
  series_every: 20
  fields: [damage]
