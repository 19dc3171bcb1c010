# Smoke variant of ex2b-grid2 (grid 2, the base case, first 1 ms): Example 2b of the paper (Section 3.2): dynamic crack branching in a dry porous plate.
# Case b: 4e4 MPa/s; the paper reports multiple branching.
# Plate 1.0 m x 0.4 m, pre-crack 0.5 m from the left edge along mid-height (traction-free faces),
# tension sigma(t) on top and bottom: a ramp at 4e4 MPa/s to 10 MPa, then held; left and right
# faces free. Material: the shared soft rock of docs/examples.md (not given in the paper), with
# G_cr from the calibration study there. Magnification 25 on every deformed-configuration plot.
name: ex2b-smoke
dimension: 2
domain:
  box: {min: [0.0, 0.0], max: [1.0, 0.4]}
  points: [200, 80]           # grid 2 (the base case): spacing 5e-3 m
  thickness: 1.0
horizon: {length: 0.02}          # delta = l = 0.02 m
material:
  youngs_modulus: 5.0e9          # Pa
  poissons_ratio: 0.2
  cosserat_shear_modulus: 1.0e9  # Pa
  cosserat_length: 0.02          # m
  stabilization: 0.5
  solid_density: 2000.0          # kg/m^3
  porosity: 0.2
regions:
  # One horizon along the loaded faces never fails: the traction layers end at the plate's corners,
  # where the stress concentrates and, unguarded, damages the corners before the crack runs
  # (docs/examples.md). The paper shows no damage there.
  top_guard: {box: {min: [-1.0, 0.38], max: [2.0, 1.0]}, no_fail: true}
  bottom_guard: {box: {min: [-1.0, -1.0], max: [2.0, 0.02]}, no_fail: true}
fracture:
  energy_release_rate: 2600.0      # J/m^2, the calibration study of docs/examples.md
  critical_damage: 0.35
  precracks:
    - {from: [-0.01, 0.2], to: [0.5, 0.2]}
boundaries:
  - face: top
    traction: {y: {function: ramp_hold, value: 1.0e7, ramp_time: 2.5e-4}}
  - face: bottom
    traction: {y: {function: ramp_hold, value: -1.0e7, ramp_time: 2.5e-4}}
time:
  end: 1.0e-3
  step: auto
  safety: 0.8
output:
  times: [5.0e-4, 1.0e-3]
  series_every: 10
  fields: [displacement, velocity, micro_rotation, stress, damage, fractured, crack_width]
  plot: {field: damage, component: magnitude, magnification: 25}
