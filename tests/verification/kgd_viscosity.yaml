# V14 (validation.md, docs/hydraulic-fracture.md): a viscosity-dominated KGD hydraulic fracture.
# V11's block, grid, rock and dry skeleton with a fluid 1000 times more viscous (1 Pa s), four
# times the rate and a tenth of the fracture energy: dimensionless toughness 0.22 (the M vertex
# holds below about 1). M vertex: l from 0.45 m at 7 s to 1.31 m at 64 s, opening at the source
# 452 um, net pressure 2.87 MPa at the source. Run by scripts/validate-hydraulic-fracture.sh with
# check_kgd_viscosity.py; no confining stress (docs/hydraulic-fracture.md, "V14").
name: kgd-viscosity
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
  crack_width: normal  # (49'): the fracture spaces hold the whole opening, so the cubic law sees it
  precracks:
    - {from: [-0.45, 2.0], to: [0.45, 2.0]}  # mirrored across the symmetry face
boundaries:
  - {face: left, symmetry: true}
  - {face: right, displacement: {x: 0, y: 0}}
  - {face: top, displacement: {y: 0}}
  - {face: bottom, displacement: {y: 0}}
time:
  end: 64.0
  step: 4.0e-3
  quasi_static: {}
output:
  times: [32.0, 48.0, 64.0]
  series_every: 200
  fields: [displacement, damage, fractured, crack_width, fracture_pressure]
  probes: {wellbore: [0.0, 2.0]}
