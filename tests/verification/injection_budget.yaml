# Water budget of injection into a pre-crack (issue 5, docs/hydraulic-fracture.md): a saturated block,
# water injected at the mouth, a drained top face; the budget of the fracture spaces must close at every row.
# A fluid-driven crack runs with the quasi-static solid and the crack-compliance coupling (the
# dynamic skeleton is refused: it gains energy the injection never put in).
dimension: 2
domain:
  box: {min: [0, 0], max: [0.2, 0.1]}
  spacing: 0.005
horizon: {factor: 3}
material:
  youngs_modulus: 2.0e10
  poissons_ratio: 0.2
  cosserat_shear_modulus: 5.0e9
  solid_density: 1800
  porosity: 0.19
fluid:
  water: {viscosity: 1.0e-3}
  hydraulic_conductivity: 8.0e-9
  retention: {model: saturated}
  order: fluid_first
  crack_compliance: auto
  injection: {at: [0.0, 0.05], rate: 0.2, radius: 0.012}
fracture:
  energy_release_rate: 100
  precracks:
    - {from: [-0.01, 0.05], to: [0.05, 0.05]}
boundaries:
  - {face: top, pressure: 0}
time: {end: 2.0e-4, step: 2.0e-6, quasi_static: {}}
output:
  every: 50
  series_every: 10
  fields: [displacement, damage, fractured, crack_width, pore_pressure, fracture_pressure]
