# A probe may not take a crack-pressure column's name (series.csv would hold two p_far_field).
# expect: output.probes.far_field
dimension: 2
domain: {box: {min: [0, 0], max: [1.0, 0.5]}, spacing: 0.05}
horizon: {factor: 3}
material: {youngs_modulus: 5.0e9, poissons_ratio: 0.2, solid_density: 2000, porosity: 0.2}
fluid:
  hydraulic_conductivity: 1.0e-8
  retention: {air_entry_pressure: 5.0e5, n: 1.8}
time: {end: 1.0e-5}
output: {probes: {far_field: [0.1, 0.1]}}
