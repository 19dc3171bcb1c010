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

KgdFracture kgd_viscosity_vertex(const KgdInput& in, double t) {
  check_time(t);
  const KgdScales s = kgd_scales(in);
  const double e = s.plane_strain_modulus, m = s.viscosity_factor, q3 = std::pow(in.total_rate, 3);
  return {0.6159 * std::pow(e * q3 * std::pow(t, 4) / m, 1.0 / 6.0), 1.1265 * std::pow(m * q3 * t * t / e, 1.0 / 6.0),
          std::numeric_limits<double>::quiet_NaN()};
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
