// Faces that act where the face is (formulation.md §7): a prescribed pressure reflected odd about
// its value and a roller reflected as a moving mirror converge at second order in the spacing,
// where the boundary-layer method (the value on the layer's points, `method: layer`) converges at
// first; a block compressed through its faces carries a uniform total stress up to its faces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <functional>

#include "muppm/solvers/explicit_dynamics.hpp"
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
double largest_error(const ExplicitDynamics<2>& sim, Value&& value, const std::function<double(double)>& exact, double scale) {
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
  b.extra = "fluid:\n  water: {density: 1000, viscosity: 1.0e-3, bulk_modulus: 2.2e9}\n  hydraulic_conductivity: 1.0e-6\n"
            "  retention: " + retention + "\n  bulk_flow: implicit\n"
            "boundaries:\n  - {face: left, symmetry: true}\n  - {face: right, symmetry: true}\n" +
            fmt::format("  - {{face: bottom, pressure: {}, method: {}}}\n  - {{face: top, pressure: {}, method: {}}}\n", p_bottom,
                        method, p_top, method) +
            fmt::format("initial:\n  - {{pressure: {}}}\n", 0.5 * (p_bottom + p_top));
  ExplicitDynamics<2> sim(test::block_case(b));
  auto& fluid = *sim.fluid();
  const auto& p = fluid.state().pressure;
  for (int k = 0; k < 400; ++k) {
    const std::vector<double> before = p;
    fluid.advance(1.0e4 * k, 1.0e4, sim.mesh(), sim.state());
    double change = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) change = std::max(change, std::abs(p[i] - before[i]));
    if (change < 1e-9 * std::abs(p_top - p_bottom)) break;
  }
  if (std::getenv("MUPPM_FACES_DEBUG"))
    for (Index i = 0; i < sim.cloud().size(); ++i)
      if (std::abs(sim.cloud().position[i][0] - 1.5 / rows) < 1e-9)
        std::printf("%s %d y %.4f p %.1f exact %.1f\n", method.c_str(), rows, sim.cloud().position[i][1], p[i], exact(sim.cloud().position[i][1]));
  return largest_error(sim, [&](Index i) { return p[i]; }, exact, std::abs(p_top - p_bottom));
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
  EXPECT_GT(layer.back(), 1e-3);                   // the layer's value acts outside the face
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
