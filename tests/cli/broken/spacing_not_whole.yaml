# A spacing that does not divide the box is named with its line, and only it: the injection
# radius, whose default is the horizon, is not reported as zero because of it.
# expect: domain.spacing
# absent: fluid.injection.radius
dimension: 2
domain: {box: {min: [0, 0], max: [1.0, 0.5]}, spacing: 0.0375}
horizon: {factor: 3}
material: {youngs_modulus: 2.0e10, poissons_ratio: 0.2, cosserat_shear_modulus: 5.0e9, solid_density: 1800, porosity: 0.2}
fluid:
  hydraulic_conductivity: 1.0e-9
  retention: {model: saturated}
  fracture_flow: implicit
  injection: {at: [0.0, 0.25], rate: 1.0e-6}
time: {end: 1.0e-3}
