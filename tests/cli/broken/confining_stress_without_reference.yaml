# A confining stress only sets the reference of crack_pressure_reference: a dry dynamic case, where
# it would do nothing, is refused with its line.
# expect: fracture.confining_stress
dimension: 2
domain: {box: {min: [0, 0], max: [1.0, 0.5]}, spacing: 0.05}
horizon: {factor: 3}
material: {youngs_modulus: 2.0e10, poissons_ratio: 0.2, cosserat_shear_modulus: 5.0e9, solid_density: 1800}
fracture: {energy_release_rate: 100, confining_stress: 1.0e7}
time: {end: 1.0e-3}
