# bench/compare-lammps.sh: dry micropolar block of 41^3 points (spacing 5 mm), horizon 3.015
# spacings (about 112 bonds per point), no fracture, 100 steps of 1e-7 s; the same block, material
# and initial velocity as bench/lammps/in.block.lps.
dimension: 3
domain: {box: {min: [0, 0, 0], max: [0.205, 0.205, 0.205]}, spacing: 0.005}
horizon: {factor: 3.015}
material: {youngs_modulus: 5.0e9, poissons_ratio: 0.2, cosserat_shear_modulus: 1.0e9, solid_density: 2000, porosity: 0.2}
initial:
  - velocity: [0.1, 0.05, 0.02]
time: {end: 1.0e-5, step: 1.0e-7}
output: {every: 100000, series_every: 100000, fields: [displacement]}
