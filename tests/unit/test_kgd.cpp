// The KGD closed forms checked against each other and against relations they must satisfy
// independently of their constants: the injected volume fills the fracture, the K-vertex opening
// is that of a Griffith crack under its uniform pressure, and that crack is at K_I = K_Ic.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "muppm/analysis/kgd.hpp"
#include "muppm/core/error.hpp"

using namespace muppm;

namespace {

// Example 1 (docs/examples.md): K = 14.2 GPa, mu = 11.3 GPa, G_cr = 100 N/m, water 1e-3 Pa s,
// q = 1e-4 m^2/min into the modelled wing, so Q0 = 2q.
KgdInput example1() {
  const double bulk = 14.2e9, shear = 11.3e9;
  KgdInput in;
  in.youngs_modulus = 9.0 * bulk * shear / (3.0 * bulk + shear);
  in.poissons_ratio = (3.0 * bulk - 2.0 * shear) / (2.0 * (3.0 * bulk + shear));
  in.viscosity = 1e-3;
  in.fracture_energy = 100.0;
  in.total_rate = 2.0 * 1e-4 / 60.0;
  return in;
}

// Volume of a symmetric opening profile w(x) on [-l, l], by Gauss-Chebyshev on x = l sin(theta)
// (exact for the K-vertex ellipse, accurate for any profile with square-root ends).
template <class Opening>
double fracture_volume(Opening w, double l) {
  const int n = 2000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double theta = -0.5 * std::numbers::pi + (k + 0.5) * std::numbers::pi / n;
    sum += w(l * std::sin(theta)) * l * std::cos(theta);
  }
  return sum * std::numbers::pi / n;
}

}  // namespace

TEST(Kgd, ToughnessVertexVolumeBalance) {
  const KgdInput in = example1();
  for (double t : {60.0, 240.0, 600.0}) {
    const KgdFracture f = kgd_toughness_vertex(in, t);
    const double volume = fracture_volume([&](double x) { return kgd_toughness_vertex_opening(in, t, x); }, f.half_length);
    EXPECT_NEAR(volume / (in.total_rate * t), 1.0, 1e-3) << "t = " << t;
  }
}

TEST(Kgd, ToughnessVertexIsAGriffithCrackAtItsToughness) {
  const KgdInput in = example1();
  const KgdScales s = kgd_scales(in);
  const KgdFracture f = kgd_toughness_vertex(in, 300.0);
  // Uniform pressure p on a crack of half-length l opens it by 4 p l / E' at the centre ...
  EXPECT_NEAR(f.wellbore_width / (4.0 * f.net_pressure * f.half_length / s.plane_strain_modulus), 1.0, 1e-3);
  // ... and loads its tips to K_I = p (pi l)^1/2, which the propagating fracture holds at K_Ic.
  EXPECT_NEAR(f.net_pressure * std::sqrt(std::numbers::pi * f.half_length) / s.toughness, 1.0, 1e-3);
}

// The radial K vertex checked by what it must be: a penny crack under its uniform pressure p,
// opened by Sneddon's w(0) = 8 p R / (pi E') (volume 2/3 pi w(0) R^2 = Q0 t: the water fills it),
// loaded to K_I = 2 p (R / pi)^1/2 = K_Ic at its front, with R ~ t^2/5, w ~ t^1/5, p ~ t^-1/5.
TEST(Kgd, RadialToughnessVertexIsAPennyCrackAtItsToughness) {
  KgdInput in = example1();
  in.total_rate = 2.84e-5;  // m^3/s
  const KgdScales s = kgd_scales(in);
  for (double t : {10.0, 64.0, 640.0}) {
    const RadialFracture f = radial_toughness_vertex(in, t);
    EXPECT_NEAR(f.centre_width / (8.0 * f.net_pressure * f.radius / (std::numbers::pi * s.plane_strain_modulus)), 1.0, 1e-3);
    EXPECT_NEAR(2.0 / 3.0 * std::numbers::pi * f.centre_width * f.radius * f.radius / (in.total_rate * t), 1.0, 1e-3);
    EXPECT_NEAR(2.0 * f.net_pressure * std::sqrt(f.radius / std::numbers::pi) / s.toughness, 1.0, 1e-3);
  }
  const RadialFracture a = radial_toughness_vertex(in, 1.0), b = radial_toughness_vertex(in, 32.0);
  EXPECT_NEAR(b.radius / a.radius, 4.0, 1e-9);
  EXPECT_NEAR(b.centre_width / a.centre_width, 2.0, 1e-9);
  EXPECT_NEAR(b.net_pressure / a.net_pressure, 0.5, 1e-9);
  // K_m grows as t^1/9 at a fixed rate; the same K_m for the same t^2 / Q0^3.
  EXPECT_NEAR(radial_dimensionless_toughness(in, 1024.0) / radial_dimensionless_toughness(in, 1.0), std::pow(2.0, 10.0 / 9.0),
              1e-9);
  KgdInput faster = in;
  faster.total_rate = 4.0 * in.total_rate;
  EXPECT_NEAR(radial_dimensionless_toughness(faster, 8.0) / radial_dimensionless_toughness(in, 1.0), 1.0, 1e-12);
}

TEST(Kgd, PowerLawsInTime) {
  const KgdInput in = example1();
  const KgdFracture k1 = kgd_toughness_vertex(in, 100.0), k8 = kgd_toughness_vertex(in, 800.0);
  EXPECT_NEAR(k8.half_length / k1.half_length, 4.0, 1e-9);        // t^2/3
  EXPECT_NEAR(k8.wellbore_width / k1.wellbore_width, 2.0, 1e-9);  // t^1/3
  EXPECT_NEAR(k8.net_pressure / k1.net_pressure, 0.5, 1e-9);      // t^-1/3
  const KgdFracture m1 = kgd_viscosity_vertex(in, 100.0), m8 = kgd_viscosity_vertex(in, 800.0);
  EXPECT_NEAR(m8.half_length / m1.half_length, 4.0, 1e-9);
  EXPECT_NEAR(m8.wellbore_width / m1.wellbore_width, 2.0, 1e-9);
}

TEST(Kgd, ViscosityVertexAndGeertsmaDeKlerkAgree) {
  // Geertsma-de Klerk is the classical approximation of the zero-toughness fracture: within
  // 10 % of the M vertex in length and opening, and it conserves the injected volume with its
  // elliptic profile.
  KgdInput in = example1();
  in.viscosity = 10.0;
  const double t = 120.0;
  const KgdFracture m = kgd_viscosity_vertex(in, t), g = kgd_geertsma_de_klerk(in, t);
  EXPECT_NEAR(g.half_length / m.half_length, 1.0, 0.10);
  EXPECT_NEAR(g.wellbore_width / m.wellbore_width, 1.0, 0.10);
  EXPECT_NEAR(0.5 * std::numbers::pi * g.wellbore_width * g.half_length / (in.total_rate * t), 1.0, 2e-3);
  // The M-vertex opening integrates to Q0 t with the shape factor of its profile, about 1.44.
  EXPECT_NEAR(in.total_rate * t / (m.wellbore_width * m.half_length), 1.44, 0.01);
}

// The M vertex's first-order profile (docs/kgd.md) satisfies what the fracture must: its pressure
// is the elastic integral of its opening (checked by quadrature against the closed forms), the
// injected water fills it with the vertex's length and opening, and the flow through it obeys the
// lubrication equation, Pi'(xi) = -(F(xi) + 2/3 xi Omega) / Omega^3, F = int_xi^1 Omega.
namespace {
double shape_slope(double s) {  // dOmega/dxi of kgd_viscosity_vertex_shape, by its terms
  const double q = 1.0 - s * s, r = std::sqrt(q);
  const double log_term = s == 0.0 ? 0.0 : 4.0 * s * std::log((1.0 - r) / (1.0 + r));
  return -std::sqrt(3.0) * 4.0 / 3.0 * s * std::pow(q, -1.0 / 3.0) + 0.15601 * 10.0 / 3.0 * s * std::pow(q, 2.0 / 3.0) +
         0.066322 * log_term;
}
// int_xi^1 Omega by Gauss-Chebyshev on s = cos(theta) (the weight takes the (1 - s^2)^(2/3) end).
double shape_integral(double xi) {
  const int n = 20000;
  const double top = std::acos(xi);
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double theta = (k + 0.5) * top / n;
    sum += kgd_viscosity_vertex_shape(std::cos(theta)) * std::sin(theta);
  }
  return sum * top / n;
}
}  // namespace

TEST(Kgd, ViscosityVertexPressureIsTheElasticIntegralOfItsOpening) {
  const int n = 200000;
  for (double xi : {0.0, 0.3, 0.6, 0.8}) {
    // PV int_-1^1 Omega'(s) / (xi - s) ds with the singular part subtracted, s = cos(theta).
    const double f0 = shape_slope(xi);
    double sum = f0 * std::log((1.0 + xi) / (1.0 - xi));
    for (int k = 0; k < n; ++k) {
      const double theta = (k + 0.5) * std::numbers::pi / n, s = std::cos(theta);
      sum += (shape_slope(s) - f0) / (xi - s) * std::sin(theta) * std::numbers::pi / n;
    }
    EXPECT_NEAR(sum / (4.0 * std::numbers::pi), kgd_viscosity_vertex_shape_pressure(xi), 2e-4) << "xi = " << xi;
  }
}

TEST(Kgd, ViscosityVertexProfileHoldsTheWaterAndObeysLubrication) {
  // Volume: gamma^2 int_-1^1 Omega = 1 gives the length factor and gamma Omega(0) the opening's.
  const double gamma = 1.0 / std::sqrt(2.0 * shape_integral(0.0));
  EXPECT_NEAR(gamma / 0.6159, 1.0, 0.01);
  EXPECT_NEAR(gamma * kgd_viscosity_vertex_shape(0.0) / 1.1265, 1.0, 0.01);
  for (double xi = 0.2; xi < 0.81; xi += 0.1) {
    const double h = 1e-4, omega = kgd_viscosity_vertex_shape(xi);
    const double slope = (kgd_viscosity_vertex_shape_pressure(xi + h) - kgd_viscosity_vertex_shape_pressure(xi - h)) / (2 * h);
    const double lubrication = -(shape_integral(xi) + 2.0 / 3.0 * xi * omega) / std::pow(omega, 3);
    EXPECT_NEAR(slope / lubrication, 1.0, 0.05) << "xi = " << xi;  // a first-order solution: 1-4 %
  }
  // The dimensional profile: eps E' Pi(x / l), the value at the source the vertex's net pressure.
  KgdInput in = example1();
  in.viscosity = 10.0;
  const KgdFracture m = kgd_viscosity_vertex(in, 50.0);
  EXPECT_DOUBLE_EQ(kgd_viscosity_vertex_net_pressure(in, 50.0, 0.0), m.net_pressure);
  EXPECT_GT(m.net_pressure, kgd_viscosity_vertex_net_pressure(in, 50.0, 0.5 * m.half_length));
  EXPECT_TRUE(std::isnan(kgd_viscosity_vertex_net_pressure(in, 50.0, m.half_length)));
  // Against Geertsma-de Klerk's pressure at the source, 1.09 (E'^2 mu / t)^1/3: 1.149 of it.
  EXPECT_NEAR(m.net_pressure / kgd_geertsma_de_klerk(in, 50.0).net_pressure, 1.0, 0.15);
}

TEST(Kgd, DimensionlessToughnessSelectsTheRegime) {
  KgdInput in = example1();
  const double k = kgd_dimensionless_toughness(in);
  EXPECT_NEAR(k, 5.5, 0.1);  // water at 1e-3 Pa s: toughness-dominated (docs/examples.md)
  EXPECT_EQ(kgd_regime(in), "toughness");
  // K scales as mu^-1/4: a fluid 10^4 times more viscous divides it by 10.
  in.viscosity *= 1e4;
  EXPECT_NEAR(kgd_dimensionless_toughness(in), 0.1 * k, 1e-9 * k);
  EXPECT_EQ(kgd_regime(in), "viscosity");
  // In the viscosity regime the M vertex is shorter than the K vertex would be, and vice versa.
  EXPECT_LT(kgd_viscosity_vertex(in, 60.0).half_length, kgd_toughness_vertex(in, 60.0).half_length);
  EXPECT_GT(kgd_viscosity_vertex(example1(), 60.0).half_length, kgd_toughness_vertex(example1(), 60.0).half_length);
}

TEST(Kgd, VertexLengthRatioIsAFunctionOfTheToughnessAlone) {
  // l_K / l_M = (0.9324 / 0.6159) K^-2/3 at every time: the three formulas share their scales.
  for (double mu : {1e-3, 1e-1, 10.0}) {
    KgdInput in = example1();
    in.viscosity = mu;
    const double ratio = kgd_toughness_vertex(in, 77.0).half_length / kgd_viscosity_vertex(in, 77.0).half_length;
    EXPECT_NEAR(ratio / (0.9324 / 0.6159 * std::pow(kgd_dimensionless_toughness(in), -2.0 / 3.0)), 1.0, 1e-9);
  }
}

TEST(Kgd, Example1WingLengthsOfTheDesign) {
  // docs/examples.md: with Q0 = 2q the K-vertex wing is about 1.5 m at 2 min and 4.5 m at 10 min.
  const KgdInput in = example1();
  EXPECT_NEAR(kgd_toughness_vertex(in, 120.0).half_length, 1.5, 0.1);
  EXPECT_NEAR(kgd_toughness_vertex(in, 600.0).half_length, 4.5, 0.2);
}

TEST(Kgd, RejectsBadInput) {
  KgdInput in = example1();
  EXPECT_THROW(kgd_toughness_vertex(in, 0.0), Error);
  in.fracture_energy = -1.0;
  EXPECT_THROW(kgd_scales(in), Error);
  in = example1();
  in.poissons_ratio = 0.5;
  EXPECT_THROW(kgd_scales(in), Error);
}
