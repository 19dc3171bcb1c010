# A crack compliance that is neither off, auto nor a positive factor is named with its line.
# expect: fluid.crack_compliance
dimension: 2
domain: {box: {min: [0, 0], max: [1.0, 0.5]}, spacing: 0.05}
horizon: {factor: 3}
material: {youngs_modulus: 2.0e10, poissons_ratio: 0.2, cosserat_shear_modulus: 5.0e9, solid_density: 1800, porosity: 0.2}
fluid: {hydraulic_conductivity: 1.0e-9, retention: {model: saturated}, crack_compliance: -2}
time: {end: 1.0e-3}
