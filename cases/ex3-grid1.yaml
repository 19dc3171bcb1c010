# Example 3 of the paper (Section 3.3): single crack branching in an unsaturated porous plate.
# Plate 1.0 m x 0.5 m, 150 x 75 points (grid 1, spacing 6.67e-3 m), delta = l = 0.02 m; pre-crack
# 0.5 m from the left edge along mid-height; tension ramping at 2e4 MPa/s to 8 MPa (t0 = 4e-4 s)
# on top and bottom. The pores hold water at -50 kPa (suction 50 kPa, S_r = 0.993); the skeleton
# starts at the effective stress that balances it (zero total stress). The faces' pressure ramps
# from -50 kPa to 0 (docs/examples.md: over 1 ms). Material as Example 2, with its G_cr.
name: ex3-grid1
dimension: 2
domain:
  box: {min: [0.0, 0.0], max: [1.0, 0.5]}
  points: [150, 75]
horizon: {length: 0.02}
material:
  youngs_modulus: 5.0e9
  poissons_ratio: 0.2
  cosserat_shear_modulus: 1.0e9
  cosserat_length: 0.02
  stabilization: 0.5
  solid_density: 2000.0
  porosity: 0.2
fluid:
  water: {density: 1000.0, viscosity: 0.1, bulk_modulus: 2.2e9}   # viscosity as printed
  hydraulic_conductivity: 1.0e-8                                   # m/s
  retention: {model: van_genuchten, air_entry_pressure: 5.0e5, n: 1.8}
  order: solid_first
regions:
  top_guard: {box: {min: [-1.0, 0.48], max: [2.0, 1.0]}, no_fail: true}
  bottom_guard: {box: {min: [-1.0, -1.0], max: [2.0, 0.02]}, no_fail: true}
fracture:
  energy_release_rate: 2600.0
  critical_damage: 0.35
  precracks:
    - {from: [-0.01, 0.25], to: [0.5, 0.25]}
initial:
  - {pressure: -5.0e4, fracture_pressure: -5.0e4, effective_stress: zero_total_stress}
boundaries:
  - face: top
    traction: {y: {function: ramp_hold, value: 8.0e6, ramp_time: 4.0e-4}}
    pressure: {function: table, points: [[0.0, -5.0e4], [1.0e-3, 0.0]]}
  - face: bottom
    traction: {y: {function: ramp_hold, value: -8.0e6, ramp_time: 4.0e-4}}
    pressure: {function: table, points: [[0.0, -5.0e4], [1.0e-3, 0.0]]}
  - face: left
    pressure: {function: table, points: [[0.0, -5.0e4], [1.0e-3, 0.0]]}
  - face: right
    pressure: {function: table, points: [[0.0, -5.0e4], [1.0e-3, 0.0]]}
time:
  end: 4.0e-3
output:
  times: [1.0e-3, 2.0e-3, 3.0e-3, 3.5e-3, 4.0e-3]
  series_every: 10
  fields: [displacement, micro_rotation, damage, fractured, crack_width, pore_pressure, fracture_pressure, saturation]
  probes: {far_field: [0.25, 0.4], ahead: [0.75, 0.25]}
  plot: {field: damage, component: magnitude, magnification: 25}
