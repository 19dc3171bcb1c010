// The state a crack pressure alone produces next to the crack (formulation.md §6, (46a)-(46c)):
// by superposition a crack pressurised by p is the same crack under a remote tension p plus the
// uniform state sigma = -p n (x) n. LEFM's toughness sees only the first; the bond work (44)
// samples the field over a horizon and, counted from zero, sees the uniform compression too (the
// bonds ahead of the tip start out compressed by p / E'), which delays the breakdown of a
// pressurised crack by a quarter at a = 3 delta. The bond work is therefore counted from this
// reference state.
#pragma once

#include "muppm/core/types.hpp"

namespace muppm {

// sigma^r = -dp n (x) n (46a): dp >= 0 the crack pressure in excess of the pore water's push.
template <int Dim>
Mat<Dim> crack_reference_stress(double excess, const Vec<Dim>& normal) {
  return -excess * (normal * normal.transpose());
}

// The isotropic elastic strain of sigma (46b): eps = (sigma - lambda tr(sigma) / (D lambda + 2 mu) 1) / (2 mu);
// in 2-D the plane-strain strain (sigma_zz = nu tr(sigma)), D = 2.
template <int Dim>
Mat<Dim> isotropic_elastic_strain(const Mat<Dim>& sigma, double lambda, double mu) {
  const double volumetric = lambda * sigma.trace() / (Dim * lambda + 2.0 * mu);
  return (sigma - volumetric * Mat<Dim>::Identity()) / (2.0 * mu);
}

}  // namespace muppm
