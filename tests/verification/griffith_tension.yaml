# Quasi-static fracture toughness (docs/hydraulic-fracture.md, "Breakdown"): a Griffith crack under
# remote tension, V11's rock, grid and pre-crack (3 x 4 m, half-length @A@ m, the left face its
# symmetry plane), dry, tractions +-sigma(t) on top and bottom: @S0@ Pa reached in 4 s, then
# 62.5 kPa/s, with the quasi-static solid. The stress at which the first bond breaks gives the
# model's K_c, to compare with K_Ic = (G_cr E')^1/2 (tests/verification/griffith_breakdown.sh
# fills in the @...@ values).
name: griffith-tension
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
fracture:
  energy_release_rate: 100.0
  precracks:
    - {from: [-@A@, 2.0], to: [@A@, 2.0]}
boundaries:
  - {face: left, symmetry: true}
  - face: top
    traction: {y: {function: table, points: [[0.0, 0.0], [4.0, @S0@], [20.0, @S1@]]}}
  - face: bottom
    traction: {y: {function: table, points: [[0.0, 0.0], [4.0, -@S0@], [20.0, -@S1@]]}}
time:
  end: @END@
  step: 4.0e-3
  quasi_static: {}
output:
  times: [@END@]
  series_every: 25
  fields: [displacement, damage]
