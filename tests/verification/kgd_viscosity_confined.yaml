# V14 under a confining stress (docs/hydraulic-fracture.md, "V14"): kgd_viscosity.yaml with
# sigma_yy = -10 MPa on the top and bottom faces, sigma_xx = -15 MPa on the right one (so that the
# least compression stays normal to the pre-crack), the right face's two middle rows held in y
# (the load is symmetric about the crack line, so the crack stays on it), the pre-crack's water at
# 10 MPa from t = 0 and the closed faces held by contact (50). The breakdown correction's
# reference state counts the crack pressure over the 10 MPa the faces carried before
# (fracture.confining_stress, (46a)). The 3 x 4 m block of confined_crack.sh; its traction faces
# add compliance (wellbore width +16.5 %, the net pressure's means -19 / -36 % at 48 / 64 s): V14
# proper is kgd_viscosity_confined_large.yaml. Net pressure = pf_wellbore - 10 MPa;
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
regions:
  middle: {box: {min: [2.9, 1.97], max: [3.2, 2.03]}}
  upper: {box: {min: [2.9, 2.03], max: [3.2, 4.2]}}
  lower: {box: {min: [2.9, -0.2], max: [3.2, 1.97]}}
boundaries:
  - {face: left, symmetry: true}
  - {face: right, region: upper, traction: {x: -1.5e7}}
  - {face: right, region: middle, traction: {x: -1.5e7}, displacement: {y: 0}}
  - {face: right, region: lower, traction: {x: -1.5e7}}
  - {face: top, traction: {y: -1.0e7}}
  - {face: bottom, traction: {y: 1.0e7}}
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
