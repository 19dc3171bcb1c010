// Micromoduli of the bond-spring stabilization, per dimension (formulation.md §4, table).
#pragma once

#include <numbers>

#include "muppm/physics/material.hpp"

namespace muppm {

struct Stabilization {
  double c_u = 0.0;      // translation micromodulus
  double c_theta = 0.0;  // micro-rotation micromodulus
  double G = 0.0;        // dimensionless factor
  // A point without correspondence stress (ill-conditioned K, §2) keeps only these springs; it
  // takes them at full strength (factor 1: the bulk stiffness of c_u) rather than G, so that it
  // stays a material point instead of a loosely held one (formulation.md §6, decisions).
  double spring_only = 1.0;
  double factor(bool has_correspondence) const { return has_correspondence ? G : spring_only; }
};

// c_u: 3-D 18K/(pi d^4); 2-D 12(lambda+mu)/(pi d^3 h). c_theta: 3 mu l^2/(pi d^4) or /(pi d^3 h).
inline Stabilization stabilization_micromoduli(int dim, const MaterialSpec& m, double horizon, double thickness) {
  const double pi = std::numbers::pi;
  Stabilization s;
  s.G = m.stabilization;
  const double l2 = m.cosserat_length * m.cosserat_length;
  if (dim == 3) {
    const double d4 = horizon * horizon * horizon * horizon;
    s.c_u = 18.0 * m.bulk_3d() / (pi * d4);
    s.c_theta = 3.0 * m.shear * l2 / (pi * d4);
  } else {
    const double d3h = horizon * horizon * horizon * thickness;
    s.c_u = 12.0 * (m.lambda + m.shear) / (pi * d3h);
    s.c_theta = 3.0 * m.shear * l2 / (pi * d3h);
  }
  return s;
}

// Bond-based micromodulus whose uniaxial-strain modulus is M (nu = 1/4 bond-based solid):
// 3-D 10 M/(pi d^4), 2-D 8 M/(pi d^3 h). Used only by the stable-step bound (formulation.md §8).
inline double bond_micromodulus_for_modulus(int dim, double modulus, double horizon, double thickness) {
  const double pi = std::numbers::pi;
  if (dim == 3) return 10.0 * modulus / (pi * horizon * horizon * horizon * horizon);
  return 8.0 * modulus / (pi * horizon * horizon * horizon * thickness);
}

}  // namespace muppm
