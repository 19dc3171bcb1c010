# V12 for a fluid-driven crack: injection into a pre-crack with the quasi-static solid (adaptive
# damping, breakage relaxation), the implicit fracture step with the crack-compliance coupling and
# its redistribution, the implicit bulk flow and a symmetry face; its files must not depend on the
# thread count. A shrunk V11 (kgd_toughness.yaml) at ten times the rate, so the crack grows in 4 s.
dimension: 2
domain:
  box: {min: [0.0, 0.0], max: [1.5, 2.0]}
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
  water: {density: 1000.0, viscosity: 1.0e-3, bulk_modulus: 2.2e9}
  hydraulic_conductivity: 1.0e-10
  retention: {model: saturated}
  order: fluid_first
  bulk_flow: implicit
  fracture_flow: implicit
  crack_compliance: auto
  injection: {at: [0.0, 1.0], rate: 1.6666667e-5}
fracture:
  energy_release_rate: 100.0
  contact: true  # closed faces (50): its loop too must not depend on the thread count
  precracks:
    - {from: [-0.3, 1.0], to: [0.3, 1.0]}
boundaries:
  - {face: left, symmetry: true}
  - {face: right, displacement: {x: 0, y: 0}, pressure: 0}
  - {face: top, displacement: {y: 0}}
  - {face: bottom, displacement: {y: 0}}
time:
  end: 4.0
  step: 4.0e-3
  quasi_static: {}
output:
  times: [2.0, 4.0]
  series_every: 25
  fields: [displacement, micro_rotation, damage, fractured, crack_width, pore_pressure, fracture_pressure]
  probes: {wellbore: [0.0, 1.0]}
