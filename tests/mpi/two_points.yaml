# Two points: more processes than this are refused (tests/mpi/too_many_processes.sh).
dimension: 2
domain:
  box: {min: [0, 0], max: [0.002, 0.001]}
  spacing: 0.001
horizon: {factor: 3}
material: {youngs_modulus: 5.0e9, poissons_ratio: 0.2, cosserat_shear_modulus: 1.0e9, solid_density: 2000, porosity: 0.2}
time: {end: 1.0e-6}
