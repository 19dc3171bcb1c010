// The skeleton's material parameters as read from a case, and the quantities derived from them.
#pragma once

#include <cmath>
#include <map>
#include <string>

namespace muppm {

struct MaterialSpec {
  std::string model = "micropolar_elastic";
  double lambda = 0.0;                       // Lame's first constant (Pa); plane strain uses the 3-D value
  double shear = 0.0;                        // mu (Pa)
  double cosserat_shear = 0.0;               // mu_c (Pa)
  double cosserat_length = 0.0;              // l (m)
  double stabilization = 0.5;                // G, dimensionless (formulation.md §4)
  double solid_density = 0.0;                // rho_s, intrinsic (kg/m^3)
  double porosity = 0.0;                     // phi
  double micro_inertia_length = 0.0;         // l_I (m), I = (1 - phi) rho_s l_I^2 (formulation.md §5)
  std::map<std::string, double> parameters;  // a registered model's own keys (SolidModelEntry::read_extra)

  double bulk_3d() const { return lambda + 2.0 * shear / 3.0; }
  double youngs() const { return shear * (3.0 * lambda + 2.0 * shear) / (lambda + shear); }
  double poisson() const { return lambda / (2.0 * (lambda + shear)); }
  double p_wave_modulus() const { return lambda + 2.0 * shear; }
  double plane_strain_modulus() const { return youngs() / (1.0 - poisson() * poisson()); }  // E' = E / (1 - nu^2)
  // Dry mixture density (1) with S_r = 0: (1 - phi) rho_s.
  double dry_density() const { return (1.0 - porosity) * solid_density; }
  double shear_wave_speed() const { return std::sqrt(shear / dry_density()); }  // of the dry skeleton
  // Micro-inertia per unit volume (formulation.md §5).
  double micro_inertia() const { return dry_density() * micro_inertia_length * micro_inertia_length; }
};

}  // namespace muppm
