# expect: time.stop_at_breakage
# A run that stops at its first breakage needs bonds that can break.
dimension: 2
domain:
  box: {min: [0, 0], max: [0.1, 0.05]}
  spacing: 0.005
horizon: {factor: 3}
material:
  youngs_modulus: 5.0e9
  poissons_ratio: 0.2
  cosserat_shear_modulus: 1.0e9
  solid_density: 2000
  porosity: 0.2
boundaries:
  - face: top
    traction: {y: {function: ramp_hold, value: 1.0e6, ramp_time: 2.0e-5}}
  - face: bottom
    displacement: {x: 0, y: 0}
time: {end: 1.0e-4, stop_at_breakage: true}
output: {every: 20}
