# bench/compare-lammps.sh: the block of lammps-block-dry.yaml fully coupled: pore water of
# Examples 3-4 (unsaturated at -50 kPa, zero total stress, sealed: the same points) and
# fracture on (bond work, breakage test and damage every step; nothing breaks at this load).
dimension: 3
domain: {box: {min: [0, 0, 0], max: [0.205, 0.205, 0.205]}, spacing: 0.005}
horizon: {factor: 3.015}
material: {youngs_modulus: 5.0e9, poissons_ratio: 0.2, cosserat_shear_modulus: 1.0e9, solid_density: 2000, porosity: 0.2}
fluid:
  water: {viscosity: 0.1}
  hydraulic_conductivity: 1.0e-8
  retention: {air_entry_pressure: 5.0e5, n: 1.8}
fracture: {energy_release_rate: 2600.0}
initial:
  - velocity: [0.1, 0.05, 0.02]
    pressure: -5.0e4
    effective_stress: zero_total_stress
time: {end: 1.0e-5, step: 1.0e-7}
output: {every: 100000, series_every: 100000, fields: [displacement]}
