# V14, the viscosity-dominated KGD against the M vertex (docs/hydraulic-fracture.md, "V14";
# make validate): kgd_viscosity_confined.yaml on the 6 x 8 m block (the crack line 4 m from the
# top and bottom faces, the tip 3.9 m from the right one at 128 s), run to 128 s. Over the rows
# with the M vertex longer than 5 horizons: length -0.5 %, wellbore width +1.4 %; the net pressure
# over 0.2-0.8 l within 18.3 / 13.5 / 2.2 / 9.9 % of the vertex's profile at 48 / 64 / 96 / 128 s
# (at 32 s, 1.8 pre-crack lengths, 34.9 %: the pre-crack's start-up, docs). 270 s on 2 threads.
# check_kgd_viscosity.py RUN 0.05 0.15 0.15 0.15 0.20 1.0e7.
name: kgd-viscosity-confined-large
dimension: 2
domain:
  box: {min: [0.0, -2.0], max: [6.0, 6.0]}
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
  middle: {box: {min: [5.9, 1.97], max: [6.2, 2.03]}}
  upper: {box: {min: [5.9, 2.03], max: [6.2, 6.2]}}
  lower: {box: {min: [5.9, -2.2], max: [6.2, 1.97]}}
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
  end: 128.0
  step: 4.0e-3
  quasi_static: {}
output:
  times: [48.0, 64.0, 96.0, 128.0]  # from twice the pre-crack's length (docs)
  series_every: 200
  fields: [displacement, damage, fractured, crack_width, fracture_pressure]
  probes: {wellbore: [0.0, 2.0]}
