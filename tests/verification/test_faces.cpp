// Faces that act where the face is (formulation.md §7): a prescribed pressure reflected odd about
// its value and a roller reflected as a moving mirror converge at second order in the spacing,
// where the boundary-layer method (the value on the layer's points, `method: layer`) converges at
// first; a block compressed through its faces carries a uniform total stress up to its faces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "muppm/solvers/simulation.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

// A column 1 m tall and 3 points wide between symmetry sides.
test::Block column(int rows) {
  test::Block b;
  b.nx = 3;
  b.ny = rows;
  b.dx = 1.0 / rows;
  b.mu_c = 0.0;
  return b;
}

// The largest |value - exact(y)| over the body points, over `scale`.
template <typename Value>
double largest_error(const Simulation<2>& sim, Value&& value, const std::function<double(double)>& exact, double scale) {
  double worst = 0.0;
  for (Index i = 0; i < sim.cloud().size(); ++i)
    if (sim.cloud().in_body(i)) worst = std::max(worst, std::abs(value(i) - exact(sim.cloud().position[i][1])));
  return worst / scale;
}

// The steady pore pressure of a column between two pressure faces (bottom p_bottom, top p_top), the
// skeleton at rest: backward-Euler steps far longer than the column's diffusion time (each a Picard
// iteration of the steady problem for an unsaturated column) until the pressures stop changing.
double steady_pressure_error(int rows, const std::string& method, const std::string& retention, double p_bottom, double p_top,
                             const std::function<double(double)>& exact) {
  test::Block b = column(rows);
  b.extra =
      "fluid:\n  water: {density: 1000, viscosity: 1.0e-3, bulk_modulus: 2.2e9}\n  hydraulic_conductivity: 1.0e-6\n"
      "  retention: " +
      retention +
      "\n  bulk_flow: implicit\n"
      "boundaries:\n  - {face: left, symmetry: true}\n  - {face: right, symmetry: true}\n" +
      fmt::format("  - {{face: bottom, pressure: {}, method: {}}}\n  - {{face: top, pressure: {}, method: {}}}\n", p_bottom,
                  method, p_top, method) +
      fmt::format("initial:\n  - {{pressure: {}}}\n", 0.5 * (p_bottom + p_top));
  Simulation<2> sim(test::block_case(b));
  auto& fluid = *sim.fluid();
  const auto& p = fluid.state().pressure;
  for (int k = 0; k < 400; ++k) {
    const std::vector<double> before = p;
    fluid.advance(1.0e4 * k, 1.0e4, sim.mesh(), sim.state());
    double change = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) change = std::max(change, std::abs(p[i] - before[i]));
    if (change < 1e-9 * std::abs(p_top - p_bottom)) break;
  }
  return largest_error(
      sim, [&](Index i) { return p[i]; }, exact, std::abs(p_top - p_bottom));
}

void print_orders(const char* what, const std::vector<double>& errors) {
  std::printf("%s: largest error", what);
  for (double e : errors) std::printf(" %.3e", e);
  std::printf("; observed orders");
  for (std::size_t k = 1; k < errors.size(); ++k) std::printf(" %.2f", std::log2(errors[k - 1] / errors[k]));
  std::printf("\n");
}

double order(const std::vector<double>& e) { return std::log2(e[e.size() - 2] / e.back()); }

}  // namespace

TEST(Faces, ReflectedPressureHoldsASaturatedProfileExactly) {
  const double p_bottom = 1.0e5, p_top = 0.0;
  auto linear = [&](double y) { return p_bottom + (p_top - p_bottom) * y; };
  std::vector<double> reflected, layer;
  for (int rows : {20, 40, 80}) {
    reflected.push_back(steady_pressure_error(rows, "reflection", "{model: saturated}", p_bottom, p_top, linear));
    layer.push_back(steady_pressure_error(rows, "layer", "{model: saturated}", p_bottom, p_top, linear));
  }
  print_orders("saturated steady column, reflection", reflected);
  print_orders("saturated steady column, layer method", layer);
  for (double e : reflected) EXPECT_LT(e, 1e-8);  // a linear profile is the odd reflection's own
  EXPECT_GT(layer.back(), 1e-3);                  // the layer's value acts outside the face
  EXPECT_GT(order(layer), 0.8);
}

// The steady unsaturated column (van Genuchten, Mualem): d/dy (k_r(p) dp/dy) = 0, so the Kirchhoff
// potential K(p) = int k_r dp is linear in y between the faces' values.
TEST(Faces, ReflectedPressureConvergesAtSecondOrderInAnUnsaturatedColumn) {
  const double p_bottom = -5.0e4, p_top = -1.0e4;
  RetentionSpec r;
  r.air_entry_pressure = 5.0e4;
  r.n = 1.8;
  r.m = 1.0 - 1.0 / r.n;
  const char* retention = "{air_entry_pressure: 5.0e4, n: 1.8}";
  // K(p) tabulated from p_bottom (composite Simpson on a fine grid), inverted by bisection.
  const int samples = 200000;
  std::vector<double> kirchhoff(samples + 1, 0.0);
  const double dp = (p_top - p_bottom) / samples;
  auto kr = [&](double p) { return r.state(p).relative_permeability; };
  for (int k = 1; k <= samples; ++k) {
    const double a = p_bottom + (k - 1) * dp;
    kirchhoff[k] = kirchhoff[k - 1] + dp / 6.0 * (kr(a) + 4.0 * kr(a + 0.5 * dp) + kr(a + dp));
  }
  auto exact = [&](double y) {
    const double target = y * kirchhoff.back();
    const auto it = std::lower_bound(kirchhoff.begin(), kirchhoff.end(), target);
    const std::size_t k = std::clamp<std::size_t>(it - kirchhoff.begin(), 1, samples);
    const double w = (target - kirchhoff[k - 1]) / (kirchhoff[k] - kirchhoff[k - 1]);
    return p_bottom + (static_cast<double>(k - 1) + w) * dp;
  };
  std::vector<double> reflected, layer;
  for (int rows : {40, 80, 160}) {
    reflected.push_back(steady_pressure_error(rows, "reflection", retention, p_bottom, p_top, exact));
    layer.push_back(steady_pressure_error(rows, "layer", retention, p_bottom, p_top, exact));
  }
  print_orders("unsaturated steady column, reflection", reflected);
  print_orders("unsaturated steady column, layer method", layer);
  EXPECT_GE(order(reflected), 1.8);
  EXPECT_LT(reflected.back(), layer.back());
}

namespace {

// A dry column between two rollers (bottom and top faces held at u_y = 0, symmetry sides) under
// its weight, relaxed to rest by the quasi-static solid: u_y = (rho g_y / 2M)(y^2 - H y), M = lambda
// + 2 mu (the weight acts on the real masses, not the scaled ones).
double gravity_column_error(int rows, const std::string& method) {
  test::Block b = column(rows);
  b.porosity = 0.0;
  b.end = 0.1 * rows;  // the relaxation takes longer on a finer grid (500 steps per 10 rows)
  b.time_extra = ", step: 2.0e-3, quasi_static: {}";
  b.extra =
      "gravity: [0, -1000.0]\nboundaries:\n  - {face: left, symmetry: true}\n  - {face: right, symmetry: true}\n" +
      fmt::format(
          "  - {{face: bottom, displacement: {{y: 0}}, method: {0}}}\n  - {{face: top, displacement: {{y: 0}}, method: {0}}}\n",
          method);
  Simulation<2> sim(test::block_case(b));
  for (long k = 0; k < sim.total_steps(); ++k) sim.step(false);
  const auto& m = sim.spec().material;
  const double rho = m.dry_density(), modulus = m.lambda + 2.0 * m.shear;
  auto exact = [&](double y) { return 1000.0 * rho / (2.0 * modulus) * (y * y - y); };  // M u'' = -rho g_y
  return largest_error(
      sim, [&](Index i) { return sim.state().displacement[i][1]; }, exact, std::abs(exact(0.5)));
}

}  // namespace

TEST(Faces, ReflectedRollerConvergesAtSecondOrder) {
  std::vector<double> reflected, layer;
  for (int rows : {20, 40, 80}) {
    reflected.push_back(gravity_column_error(rows, "reflection"));
    layer.push_back(gravity_column_error(rows, "layer"));
  }
  print_orders("column between rollers under its weight, reflection", reflected);
  print_orders("column between rollers under its weight, layer method", layer);
  EXPECT_GE(order(reflected), 1.8);
  EXPECT_LT(reflected.back(), layer.back());
}

// A saturated block (undrained: no face passes water) with symmetry planes on its left and bottom,
// compressed through its top by a reflected roller while a reflected roller holds its right face:
// the total stress sigma_bar - S_r p is uniform within 1 % of the load at every body point, the
// first rows and columns next to each face included. (Next to a symmetry plane the total stress
// was off by +40 ... +57 kPa of a 1 MPa load while the pore forces there took the layer's own
// truncated shape tensor instead of its image's.)
TEST(Faces, BlockCompressedThroughItsFacesCarriesAUniformTotalStress) {
  test::Block b;
  b.nx = b.ny = 20;
  b.dx = 0.01;
  b.end = 1.0;
  b.time_extra = ", step: 1.0e-3, quasi_static: {}";
  b.extra =
      "fluid:\n  water: {density: 1000, viscosity: 1.0e-3, bulk_modulus: 2.2e9}\n  permeability: 1.0e-18\n"
      "  retention: {model: saturated}\n"
      "boundaries:\n  - {face: left, symmetry: true}\n  - {face: bottom, symmetry: true}\n"
      "  - {face: right, displacement: {x: 0}}\n"
      "  - {face: top, displacement: {y: {function: ramp_hold, value: -2.0e-5, ramp_time: 0.3}}}\n";
  Simulation<2> sim(test::block_case(b));
  for (long k = 0; k < sim.total_steps(); ++k) sim.step(false);
  sim.refresh(false);
  const auto& s = sim.state();
  const auto& f = sim.fluid()->state();
  double mean_xx = 0.0, mean_yy = 0.0;
  int count = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i)
    if (sim.cloud().in_body(i)) {
      mean_xx += s.stress[i](0, 0) - f.saturation[i] * f.pressure[i];
      mean_yy += s.stress[i](1, 1) - f.saturation[i] * f.pressure[i];
      ++count;
    }
  mean_xx /= count;
  mean_yy /= count;
  double worst = 0.0;
  for (Index i = 0; i < sim.cloud().size(); ++i)
    if (sim.cloud().in_body(i)) {
      const double sp = f.saturation[i] * f.pressure[i];
      worst = std::max({worst, std::abs(s.stress[i](1, 1) - sp - mean_yy), std::abs(s.stress[i](0, 0) - sp - mean_xx),
                        std::abs(s.stress[i](0, 1))});
    }
  std::printf("compressed block: total stress %.4g, %.4g Pa (xx, yy), largest deviation %.3g of the load\n", mean_xx, mean_yy,
              worst / std::abs(mean_yy));
  EXPECT_LT(mean_yy, -1.0e5);  // loaded
  EXPECT_LT(worst, 0.01 * std::abs(mean_yy));
}
