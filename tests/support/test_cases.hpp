// Small cases for the tests, written as YAML so that tests exercise the real reader.
#pragma once

#include <fmt/format.h>

#include <string>

#include "muppm/io/case.hpp"

namespace muppm::test {

struct Block {
  int dim = 2;
  int nx = 10, ny = 10, nz = 10;
  double dx = 0.005;
  double factor = 3.0;  // horizon / dx
  double E = 5e9, nu = 0.2, mu_c = 1e9, G = 0.5, rho_s = 2000, porosity = 0.2;
  double length = 0.0;  // cosserat length; 0: the horizon
  double end = 1e-4;
  double safety = 0.8;
  std::string extra;  // more top-level YAML (boundaries, initial, ...)
  std::string material_extra;
  std::string time_extra;  // more keys of `time`, each with a leading comma
};

inline std::string block_yaml(const Block& b) {
  const double l = b.length > 0 ? b.length : b.factor * b.dx;
  std::string box = b.dim == 2 ? fmt::format("{{min: [0, 0], max: [{}, {}]}}", b.nx * b.dx, b.ny * b.dx)
                               : fmt::format("{{min: [0, 0, 0], max: [{}, {}, {}]}}", b.nx * b.dx, b.ny * b.dx, b.nz * b.dx);
  return fmt::format(R"(dimension: {}
domain:
  box: {}
  spacing: {}
horizon: {{factor: {}}}
material:
  youngs_modulus: {}
  poissons_ratio: {}
  cosserat_shear_modulus: {}
  cosserat_length: {}
  stabilization: {}
  solid_density: {}
  porosity: {}
{}
time: {{end: {}, safety: {}{}}}
output: {{every: 1000000}}
{}
)",
                     b.dim, box, b.dx, b.factor, b.E, b.nu, b.mu_c, l, b.G, b.rho_s, b.porosity, b.material_extra, b.end,
                     b.safety, b.time_extra, b.extra);
}

inline Case block_case(const Block& b) { return read_case_text(block_yaml(b), "test-block.yaml"); }

// tests/verification/quasi_static.yaml's plate: 0.2 x 0.05 m, plane strain, quasi-static for 0.4 s,
// symmetry on the left and bottom, the right end pulled by `traction` (Pa) from t = 0.
inline Block loaded_plate(double traction) {
  Block b;
  b.nx = 40;
  b.ny = 10;
  b.dx = 0.005;
  b.E = 2.0e10;
  b.nu = 0.2;
  b.mu_c = 5.0e9;
  b.porosity = 0.0;
  b.end = 0.4;
  b.time_extra = ", step: 1.0e-3, quasi_static: {}";
  b.extra = fmt::format(
      "boundaries:\n  - {{face: left, symmetry: true}}\n  - {{face: bottom, symmetry: true}}\n"
      "  - {{face: right, traction: {{x: {}}}}}\n",
      traction);
  return b;
}

}  // namespace muppm::test
