// Plane-strain KGD hydraulic fracture in an impermeable, linearly elastic, infinite medium
// (docs/kgd.md): the toughness (K) and viscosity (M) vertex solutions of Detournay (2004, 2016),
// the Geertsma–de Klerk formulas, and the dimensionless toughness that says which one applies.
// A fracture of half-length l grows symmetrically from a line source of total rate Q0 per unit
// thickness; a model of one wing (symmetry plane at the source) injects q = Q0 / 2.
#pragma once

#include <string>

namespace muppm {

struct KgdInput {
  double youngs_modulus = 0.0;   // E (Pa)
  double poissons_ratio = 0.0;   // nu
  double viscosity = 0.0;        // mu of the injected fluid (Pa s)
  double fracture_energy = 0.0;  // G_cr (J/m^2)
  double total_rate = 0.0;       // Q0, both wings (m^2/s)
};

struct KgdScales {
  double plane_strain_modulus;  // E' = E / (1 - nu^2)
  double viscosity_factor;      // mu' = 12 mu
  double toughness;             // K_Ic = (G_cr E')^1/2
  double toughness_factor;      // K' = 4 (2/pi)^1/2 K_Ic
};

// The fracture at one instant: half-length, opening at the source, net pressure (uniform in the
// K vertex; at the source in Geertsma–de Klerk; not finite at the source in the M vertex: NaN).
struct KgdFracture {
  double half_length;
  double wellbore_width;
  double net_pressure;
};

KgdScales kgd_scales(const KgdInput& in);

// Dimensionless toughness K = K' / (E'^3 mu' Q0)^1/4, constant in time for KGD: the K vertex
// holds within about 1 % for K > 4, the M vertex for K < 1 (Detournay 2004).
double kgd_dimensionless_toughness(const KgdInput& in);
// "toughness" (K > 4), "viscosity" (K < 1) or "transition".
std::string kgd_regime(const KgdInput& in);

KgdFracture kgd_toughness_vertex(const KgdInput& in, double t);  // zero viscosity
// Zero toughness; its net pressure at the source is the first-order profile's, 0.5469 eps E'.
KgdFracture kgd_viscosity_vertex(const KgdInput& in, double t);
// Geertsma–de Klerk (1969) in the form of Economides & Nolte (2000), with the wing rate Q0/2.
KgdFracture kgd_geertsma_de_klerk(const KgdInput& in, double t);

// Opening of the K-vertex fracture at distance x from the source: w(0) (1 - (x/l)^2)^1/2, 0 outside.
double kgd_toughness_vertex_opening(const KgdInput& in, double t, double x);

// The M vertex's profiles in the first-order solution of Adachi & Detournay (2002), xi = x / l in
// [0, 1): the dimensionless opening and net pressure (docs/kgd.md),
//   Omega(xi) = A0 (1 - xi^2)^(2/3) + A1 (1 - xi^2)^(5/3) + B [4 (1 - xi^2)^1/2 + 2 xi^2 ln|(1 - s)/(1 + s)|],
//   Pi(xi) = A0 Pi0 + A1 Pi1 + B (2 - pi xi),   s = (1 - xi^2)^1/2,
// with w = eps L gamma Omega, p = eps E' Pi, eps = (mu'/(E' t))^(1/3), l = gamma L.
double kgd_viscosity_vertex_shape(double xi);
double kgd_viscosity_vertex_shape_pressure(double xi);
// Net pressure of the M vertex at distance x from the source (x in [0, l); NaN at or past the tip).
double kgd_viscosity_vertex_net_pressure(const KgdInput& in, double t, double x);

// A radial (penny-shaped) fracture in the same medium, fed at its centre by a total rate Q0 (m^3/s,
// KgdInput::total_rate): its radius, the opening at the centre and the net pressure.
struct RadialFracture {
  double radius;
  double centre_width;
  double net_pressure;
};

// The radial K vertex (zero viscosity; Savitski & Detournay 2002): a uniform pressure with the
// Sneddon opening w(0) (1 - (r/R)^2)^1/2 and K_I = K_Ic at the front,
//   R = 0.8546 (E' Q0 t / K')^2/5, w(0) = 0.6537 (K'^4 Q0 t / E'^4)^1/5, p = 0.3004 (K'^6 / (E' Q0 t))^1/5.
RadialFracture radial_toughness_vertex(const KgdInput& in, double t);
// The radial fracture's dimensionless toughness K_m = K' (t^2 / (mu'^5 Q0^3 E'^13))^1/18, which grows
// with time: the K vertex holds for K_m > 3.5, the M vertex for K_m < 1 (Savitski & Detournay 2002).
double radial_dimensionless_toughness(const KgdInput& in, double t);

}  // namespace muppm
