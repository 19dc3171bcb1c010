// Contact of closed crack faces (formulation.md §6, (50)). The paper's broken bonds carry nothing,
// so a crack under compression lets its faces pass through each other; with `fracture.contact`
// a broken bond whose ends have come closer than their reference distance pushes them apart as a
// bond of the bond-based model with the same Young's modulus would, and carries nothing in tension.
#pragma once

#include <numbers>

#include "muppm/core/types.hpp"

namespace muppm {

// The bond-based micromodulus of Young's modulus E (ν = 1/4): 12 E / (π δ⁴) in 3-D, the plane-strain
// 48 E / (5 π h δ³) in 2-D (h the thickness).
template <int Dim>
double contact_micromodulus(double youngs, double horizon, double thickness) {
  if constexpr (Dim == 3) return 12.0 * youngs / (std::numbers::pi * horizon * horizon * horizon * horizon);
  return 48.0 * youngs / (5.0 * std::numbers::pi * thickness * horizon * horizon * horizon);
}

// The contact force of a broken bond per unit volume of each end (50): c s y/|y| with the bond's
// stretch s = (|y| - |ξ|)/|ξ| < 0, zero when stretched; y = ξ + u_j - u_i points from i to j.
template <int Dim>
Vec<Dim> contact_force_density(double micromodulus, double stretch, const Vec<Dim>& y) {
  return stretch < 0.0 ? Vec<Dim>(micromodulus * stretch / y.norm() * y) : Vec<Dim>::Zero();
}

// Its stored energy per unit volume of each end, ½ c s² |ξ| (zero when stretched).
inline double contact_energy_density(double micromodulus, double stretch, double length) {
  return stretch < 0.0 ? 0.5 * micromodulus * stretch * stretch * length : 0.0;
}

}  // namespace muppm
