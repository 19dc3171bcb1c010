#include "muppm/analysis/kgd.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "muppm/core/error.hpp"

namespace muppm {

namespace {

void check_input(const KgdInput& in) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw Error(std::string("KGD: ") + name + " must be positive and finite");
  };
  positive(in.youngs_modulus, "Young's modulus");
  positive(in.viscosity, "viscosity");
  positive(in.fracture_energy, "fracture energy");
  positive(in.total_rate, "injection rate");
  if (!(in.poissons_ratio > -1.0 && in.poissons_ratio < 0.5)) throw Error("KGD: Poisson's ratio must lie in (-1, 0.5)");
}

void check_time(double t) {
  if (!(t > 0.0)) throw Error("KGD: the time must be positive");
}

// First-order M-vertex coefficients for a Newtonian fluid (Adachi & Detournay 2002, n = 1).
constexpr double kA0 = 1.7320508075688772, kA1 = -0.15601, kB = 0.066322;

// 2F1(a, 1; 1/2; z) by its series (0 <= z < 1; the terms fall as z^k).
double hypergeometric_a_1_half(double a, double z) {
  double term = 1.0, sum = 1.0;
  for (int k = 0; k < 100000 && std::abs(term) > 1e-16 * std::abs(sum); ++k) {
    term *= (a + k) / (0.5 + k) * z;
    sum += term;
  }
  return sum;
}

// eps E' of the M vertex at t: the scale of its net pressure.
double viscosity_pressure_scale(const KgdInput& in, double t) {
  const KgdScales s = kgd_scales(in);
  return std::cbrt(s.viscosity_factor / (s.plane_strain_modulus * t)) * s.plane_strain_modulus;
}

}  // namespace

KgdScales kgd_scales(const KgdInput& in) {
  check_input(in);
  KgdScales s{};
  s.plane_strain_modulus = in.youngs_modulus / (1.0 - in.poissons_ratio * in.poissons_ratio);
  s.viscosity_factor = 12.0 * in.viscosity;
  s.toughness = std::sqrt(in.fracture_energy * s.plane_strain_modulus);
  s.toughness_factor = 4.0 * std::sqrt(2.0 / std::numbers::pi) * s.toughness;
  return s;
}

double kgd_dimensionless_toughness(const KgdInput& in) {
  const KgdScales s = kgd_scales(in);
  return s.toughness_factor / std::pow(std::pow(s.plane_strain_modulus, 3) * s.viscosity_factor * in.total_rate, 0.25);
}

std::string kgd_regime(const KgdInput& in) {
  const double k = kgd_dimensionless_toughness(in);
  if (k > 4.0) return "toughness";
  if (k < 1.0) return "viscosity";
  return "transition";
}

KgdFracture kgd_toughness_vertex(const KgdInput& in, double t) {
  check_time(t);
  const KgdScales s = kgd_scales(in);
  const double e = s.plane_strain_modulus, k = s.toughness_factor, qt = in.total_rate * t;
  return {0.9324 * std::pow(e * qt / k, 2.0 / 3.0), 0.6828 * std::cbrt(k * k * qt / (e * e)),
          0.1831 * std::cbrt(std::pow(k, 4) / (e * qt))};
}

RadialFracture radial_toughness_vertex(const KgdInput& in, double t) {
  check_time(t);
  const KgdScales s = kgd_scales(in);
  const double e = s.plane_strain_modulus, k = s.toughness_factor, qt = in.total_rate * t;
  return {0.8546 * std::pow(e * qt / k, 0.4), 0.6537 * std::pow(std::pow(k, 4) * qt / std::pow(e, 4), 0.2),
          0.3004 * std::pow(std::pow(k, 6) / (e * qt), 0.2)};
}

double radial_dimensionless_toughness(const KgdInput& in, double t) {
  check_time(t);
  const KgdScales s = kgd_scales(in);
  const double scale = std::pow(s.viscosity_factor, 5) * std::pow(in.total_rate, 3) * std::pow(s.plane_strain_modulus, 13);
  return s.toughness_factor * std::pow(t * t / scale, 1.0 / 18.0);
}

KgdFracture kgd_viscosity_vertex(const KgdInput& in, double t) {
  check_time(t);
  const KgdScales s = kgd_scales(in);
  const double e = s.plane_strain_modulus, m = s.viscosity_factor, q3 = std::pow(in.total_rate, 3);
  return {0.6159 * std::pow(e * q3 * std::pow(t, 4) / m, 1.0 / 6.0), 1.1265 * std::pow(m * q3 * t * t / e, 1.0 / 6.0),
          viscosity_pressure_scale(in, t) * kgd_viscosity_vertex_shape_pressure(0.0)};
}

double kgd_viscosity_vertex_shape(double xi) {
  const double q = 1.0 - xi * xi, s = std::sqrt(q);
  const double log_term = xi == 0.0 ? 0.0 : 2.0 * xi * xi * std::log((1.0 - s) / (1.0 + s));
  return kA0 * std::pow(q, 2.0 / 3.0) + kA1 * std::pow(q, 5.0 / 3.0) + kB * (4.0 * s + log_term);
}

double kgd_viscosity_vertex_shape_pressure(double xi) {
  // The pressures of the three openings by the elastic integral p = E'/(4 pi) PV int w'(s)/(x - s) ds.
  const double pi = std::numbers::pi, beta = std::tgamma(0.5) * std::tgamma(2.0 / 3.0) / std::tgamma(7.0 / 6.0);
  const double z = xi * xi;
  const double pi0 = beta / (3.0 * pi) * hypergeometric_a_1_half(-1.0 / 6.0, z);
  const double pi1 = 10.0 * beta / (21.0 * pi) * hypergeometric_a_1_half(-7.0 / 6.0, z);
  return kA0 * pi0 + kA1 * pi1 + kB * (2.0 - pi * std::abs(xi));
}

double kgd_viscosity_vertex_net_pressure(const KgdInput& in, double t, double x) {
  const double xi = std::abs(x) / kgd_viscosity_vertex(in, t).half_length;
  if (!(xi < 1.0)) return std::numeric_limits<double>::quiet_NaN();
  return viscosity_pressure_scale(in, t) * kgd_viscosity_vertex_shape_pressure(xi);
}

KgdFracture kgd_geertsma_de_klerk(const KgdInput& in, double t) {
  check_time(t);
  const KgdScales s = kgd_scales(in);
  const double e = s.plane_strain_modulus, mu = in.viscosity, q3 = std::pow(0.5 * in.total_rate, 3);
  return {0.539 * std::pow(q3 * e / mu, 1.0 / 6.0) * std::pow(t, 2.0 / 3.0),
          2.36 * std::pow(q3 * mu / e, 1.0 / 6.0) * std::cbrt(t), 1.09 * std::cbrt(e * e * mu / t)};
}

double kgd_toughness_vertex_opening(const KgdInput& in, double t, double x) {
  const KgdFracture f = kgd_toughness_vertex(in, t);
  const double r = x / f.half_length;
  return std::abs(r) < 1.0 ? f.wellbore_width * std::sqrt(1.0 - r * r) : 0.0;
}

}  // namespace muppm
