# V14 under a confining stress (docs/hydraulic-fracture.md, "V14"): kgd_viscosity.yaml with
# sigma_yy = -10 MPa on the top face, sigma_xx = -15 MPa on the right one (so that the least
# compression stays normal to the pre-crack), the pre-crack's water at 10 MPa from t = 0 and the
# closed faces held by contact (50). The breakdown correction's reference state counts the crack
# pressure over the 10 MPa the faces carried before (fracture.confining_stress, (46a)). A study
# case, not a test (its net pressure is pf_wellbore - 10 MPa): over the rows with the M vertex
# longer than 5 horizons, length -1.4 %, wellbore width +20.4 %, the net pressure over
# 0.2-0.8 l within 11.4 / 13.2 % of the vertex's profile at 48 / 64 s (42.5 % at 32 s);
# check_kgd_viscosity.py RUN 0.05 0.15 0.15 0.15 0.20 1.0e7.
name: kgd-viscosity-confined
dimension: 2
domain:
  box: {min: [0.0, 0.0], max: [3.0, 4.0]}
  spacing: 0.05
horizon: {factor: 3}
material:
  bulk_modulus: 1.42e10
  shear_modulus: 1.13e10
  cosserat_shear_modulus: 5.0e9
  cosserat_length: 0.15
  solid_density: 1800.0
  porosity: 0.19
fluid:
  water: {density: 1000.0, viscosity: 1.0, bulk_modulus: 2.2e9}
  bulk_water: false
  retention: {model: saturated}
  order: fluid_first
  crack_compliance: auto
  injection: {at: [0.0, 2.0], rate: 6.6666667e-6}
fracture:
  energy_release_rate: 10.0
  contact: true
  confining_stress: 1.0e7
  crack_width: normal  # (49'): the fracture spaces hold the whole opening, so the cubic law sees it
  precracks:
    - {from: [-0.45, 2.0], to: [0.45, 2.0]}  # mirrored across the symmetry face
boundaries:
  - {face: left, symmetry: true}
  - {face: right, traction: {x: -1.5e7}}
  - {face: top, traction: {y: -1.0e7}}
  - {face: bottom, displacement: {y: 0}}
initial:
  - {fracture_pressure: 1.0e7}
time:
  end: 64.0
  step: 4.0e-3
  quasi_static: {}
output:
  times: [32.0, 48.0, 64.0]
  series_every: 200
  fields: [displacement, damage, fractured, crack_width, fracture_pressure]
  probes: {wellbore: [0.0, 2.0]}
