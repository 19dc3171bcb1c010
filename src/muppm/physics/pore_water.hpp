// The pore water's constitutive pieces (formulation.md §3, §5), each a small data + model pair:
// water (density, viscosity, compressibility), retention (van Genuchten (10)), relative
// permeability (Mualem (26)-(27)), permeability -> mobility (Darcy (24), cubic law (25), (28)) and
// storage. The kernels compose them per point; none of them knows about points or bonds.
#pragma once

#include <cmath>
#include <limits>
#include <string>

namespace muppm {

inline constexpr double standard_gravity = 9.80665;  // m/s^2, converts a hydraulic conductivity

struct WaterSpec {
  double density = 1000.0;          // rho_w (kg/m^3)
  double viscosity = 1.0e-3;        // mu_w (Pa s)
  double bulk_modulus = 2.2e9;      // K_w (Pa); inf: incompressible (allowed only while S_r < 1)
  double surface_tension = 0.0728;  // N/m: the capillary entry suction 2 sigma / a of a crack
};

// Soil-water retention (10), van Genuchten, suction s = -p: S_r = [1 + (s/s_a)^n]^(-m) for p < 0,
// 1 for p >= 0. The `saturated` model keeps S_r = 1 at every pressure.
struct RetentionSpec {
  enum class Model { van_genuchten, saturated };
  Model model = Model::van_genuchten;
  const char* model_name() const { return model == Model::saturated ? "saturated" : "van_genuchten"; }
  double air_entry_pressure = 0.0;  // s_a (Pa)
  double n = 2.0;
  double m = 0.5;  // default 1 - 1/n
  // A fracture space whose water would be saturated at every pressure cavitates below this
  // pressure instead (formulation.md §5, (27c)): S = 1 / (1 + ((p_c - p) / |p_c|)^2) for p < p_c.
  // -inf (the bulk's retention): never.
  double cavitation_pressure = -std::numeric_limits<double>::infinity();

  bool saturated() const { return model == Model::saturated; }

  // The retention of a crack of aperture a (formulation.md §5): the same curve shape, with the
  // air-entry suction of a slot, 2 sigma_w / a. An open crack drains at a few hundred pascals of
  // suction; the bulk's s_a would make an opening crack hold its water at gigapascals.
  // A saturated crack's water cavitates below `cavitation` (< 0; -inf: never).
  RetentionSpec for_aperture(double aperture, double surface_tension, double cavitation) const {
    RetentionSpec r = *this;
    if (!saturated())
      r.air_entry_pressure = 2.0 * surface_tension / aperture;
    else
      r.cavitation_pressure = cavitation;
    return r;
  }

  // S_r alone (two pow calls, not state's three): the same value as state(p).saturation.
  double saturation(double p) const {
    if (saturated()) return p >= cavitation_pressure ? 1.0 : cavitated(p).saturation;
    if (p >= 0.0) return 1.0;
    return std::pow(1.0 + std::pow(-p / air_entry_pressure, n), -m);  // (10)
  }
  // dS_r/dp (>= 0): suction drains the pores.
  double saturation_slope(double p) const { return state(p, false).slope; }
  // Mualem (26)-(27): k_r = S^1/2 [1 - (1 - S^(1/m))^m]^2.
  double relative_permeability(double s) const {
    if (saturated() || s >= 1.0) return 1.0;
    if (s <= 0.0) return 0.0;
    const double inner = 1.0 - std::pow(1.0 - std::pow(s, 1.0 / m), m);
    return std::sqrt(s) * inner * inner;
  }

  // S_r, dS_r/dp and k_r at one pressure with three pow calls: with x = s/s_a and
  // b = 1 + x^n, S = b^-m, S^(1/m) = 1/b, so 1 - S^(1/m) = x^n / b (the kernels' hot path).
  // Without `with_permeability` (storage alone) two: k_r is left at 1.
  struct State {
    double saturation = 1.0, slope = 0.0, relative_permeability = 1.0;
  };
  State state(double p, bool with_permeability = true) const {
    if (saturated()) return p >= cavitation_pressure ? State{} : cavitated(p);
    if (p >= 0.0) return {};
    const double x = -p / air_entry_pressure;
    const double xn = std::pow(x, n);
    const double b = 1.0 + xn;
    const double s = std::pow(b, -m);  // (10)
    const double slope = m * n * xn / (x * air_entry_pressure) * s / b;
    if (!with_permeability) return {s, slope, 1.0};
    const double inner = 1.0 - std::pow(xn / b, m);
    return {s, slope, std::sqrt(s) * inner * inner};
  }
  // (27c): below p_c the water boils off the space it cannot fill; C^1 at p_c, S -> 0 as p -> -inf,
  // so that a sealed crack pulled open desaturates at about p_c instead of stretching its water.
  State cavitated(double p) const {
    const double scale = -cavitation_pressure, x = (cavitation_pressure - p) / scale;
    const double s = 1.0 / (1.0 + x * x);
    return {s, 2.0 * x / scale * s * s, s};
  }
};

// Bulk permeability as the case gives it: an intrinsic permeability k (m^2), with the water's
// viscosity, or a hydraulic conductivity K_h (m/s). Two distinct keys, never guessed.
struct PermeabilitySpec {
  enum class Kind { intrinsic, conductivity } kind = Kind::intrinsic;
  double value = 0.0;

  // Mobility k/mu_w (m^2/(Pa s)) of the saturated bulk: q = -k_r mobility grad p (24).
  double mobility(const WaterSpec& w) const {
    return kind == Kind::intrinsic ? value / w.viscosity : value / (w.density * standard_gravity);
  }
};

// Storage per unit volume and pressure, C = phi dS_r/dp + phi S_r / K_w (formulation.md §5).
inline double compressibility(const WaterSpec& w) { return std::isinf(w.bulk_modulus) ? 0.0 : 1.0 / w.bulk_modulus; }
inline double storage_coefficient(double porosity, const RetentionSpec::State& st, const WaterSpec& w) {
  return porosity * (st.slope + st.saturation * compressibility(w));
}
inline double storage_coefficient(double porosity, const RetentionSpec& r, const WaterSpec& w, double p) {
  return storage_coefficient(porosity, r.state(p, false), w);
}

// The energy the pore water stores per unit volume at pressure p, psi(p) = int_0^p s C(s) ds with
// C the storage (formulation.md §8, "Instability guard"): the water's share of the coupled
// energy, which without a source can only fall. Closed form where the pores are saturated
// (p >= 0 or the saturated model: C = phi / K_w), 8-point Gauss-Legendre over the suction else.
inline double water_energy_density(double porosity, const RetentionSpec& r, const WaterSpec& w, double p) {
  const double beta = compressibility(w);
  if (r.saturated() || p >= 0.0) return 0.5 * porosity * beta * p * p;
  static constexpr double node[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static constexpr double weight[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  double sum = 0.0;  // int_p^0 (-s) C(s) ds on [p, 0], nodes mirrored about its middle
  for (int k = 0; k < 4; ++k)
    for (double side : {-1.0, 1.0}) {
      const double s = 0.5 * p * (1.0 + side * node[k]);
      sum += weight[k] * (-s) * storage_coefficient(porosity, r, w, s);
    }
  return 0.5 * (-p) * sum;
}

// Fracture space at a fractured point (25), (28): the crack of width a fills the fraction
// a / (2 d) of each of the two rows of points that border it (docs/formulation.md §5), so that
// the two rows together hold the crack's volume a d h once and carry its cubic-law flux once.
inline double fracture_fraction(double aperture, double spacing) { return aperture / (2.0 * spacing); }
// Transmissivity per unit point volume: fraction x k_f / mu_w with k_f = a^2/12 (28).
inline double fracture_mobility(double aperture, double spacing, double viscosity) {
  return fracture_fraction(aperture, spacing) * aperture * aperture / (12.0 * viscosity);
}
// A fracture pair's conductivity along a bond of influence w (13): w 2 M_ij / lambda_ij, the mean
// mobility over the mean band normaliser. `scale` multiplies first: V_i V_j makes it the implicit
// step's pair conductance, 1 (exact) the explicit rate's conductivity; one expression for both,
// because V11's stick-slip growth turns a regrouped product's round-off into other advances.
inline double fracture_pair_conductivity(double scale, double w, double mobility_i, double mobility_j, double norm_i,
                                         double norm_j) {
  return scale * w * (mobility_i + mobility_j) / (0.5 * (norm_i + norm_j));
}

struct FluidSpec {
  bool enabled = false;
  // false: the bulk holds no pore water (a dry skeleton; only the fracture spaces carry water, no
  // leak-off, no pore-pressure force of the bulk): what the KGD solutions assume (docs/kgd.md).
  bool bulk_water = true;
  WaterSpec water;
  RetentionSpec retention;
  PermeabilitySpec permeability;
  double stabilization = 0.5;           // G of the flow states (38)-(39); default the material's
  double residual_aperture = 1e-6;      // a_min (m) under the width used for fracture storage and flow
  double cavitation_pressure = -1.0e5;  // p_c (Pa) of a saturated fracture space's water (27c); -inf: never
  // Fracture-solid coupling (docs/hydraulic-fracture.md): 0 the sequential split; > 0 the
  // implicit fracture step also stores water in the crack's estimated compliance (this factor
  // times that of a straight, uniformly pressurised crack of the fracture spaces' length).
  double crack_compliance = 0.0;
  // How it is stepped: FluidNumerics (solvers/fluid_numerics.hpp).
};

// Water per unit point volume in a fracture space of fraction A at pressure p (its own
// retention (27)), and its slope d/dp: the fracture space's storage in (13).
inline double fracture_water(const FluidSpec& spec, double spacing, double fraction, double p) {
  const RetentionSpec r =
      spec.retention.for_aperture(2.0 * spacing * fraction, spec.water.surface_tension, spec.cavitation_pressure);
  return fraction * r.saturation(p) * (1.0 + p * compressibility(spec.water));
}
inline double fracture_capacity(const FluidSpec& spec, double spacing, double fraction, double p) {
  const RetentionSpec::State st =
      spec.retention.for_aperture(2.0 * spacing * fraction, spec.water.surface_tension, spec.cavitation_pressure).state(p, false);
  return fraction * (st.slope + st.saturation * compressibility(spec.water));
}

}  // namespace muppm
