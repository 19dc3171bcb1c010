// The quasi-static solid (time.quasi_static, formulation.md §8) under a load that is there from
// t = 0: every step, the first included, moves with the scaled masses, so the loaded end never
// runs past the static answer (a step load on the real masses moved it 800 times too far in
// step 1 before the masses were scaled ahead of the first step's accelerations).
#include <gtest/gtest.h>

#include "muppm/solvers/simulation.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

// The mean u_x of the points whose x lies in [lo, hi].
double mean_ux(const Simulation<2>& sim, double lo, double hi) {
  double sum = 0.0;
  int count = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    const double x = sim.cloud().position[i][0];
    if (x < lo || x > hi) continue;
    sum += sim.state().displacement[i][0];
    ++count;
  }
  return sum / count;
}

}  // namespace

TEST(QuasiStatic, StepLoadNeverOvershootsTheStaticAnswer) {
  Simulation<2> sim(test::block_case(test::loaded_plate(1.0e6)));
  const double sigma = 1.0e6, E = 2.0e10, nu = 0.2;
  const double edge_static = sigma * (1 - nu * nu) / E * 0.1975;  // u_x = eps_xx x at the last body column
  std::vector<double> edge, layer;
  for (long k = 0; k < sim.total_steps(); ++k) {
    sim.step(false);
    edge.push_back(mean_ux(sim, 0.197, 0.198));
    layer.push_back(mean_ux(sim, 0.2, 1.0));
  }
  const double layer_static = layer.back();
  EXPECT_NEAR(edge.back() / edge_static, 1.0, 0.02) << "the plate did not settle at the static answer";
  double edge_peak = 0.0, layer_peak = 0.0;
  for (std::size_t k = 0; k < edge.size(); ++k) {
    edge_peak = std::max(edge_peak, edge[k] / edge_static);
    layer_peak = std::max(layer_peak, layer[k] / layer_static);
  }
  std::printf("step 1: edge %.4g x static, layer %.4g x its end value; largest over the run: %.4f, %.4f\n", edge[0] / edge_static,
              layer[0] / layer_static, edge_peak, layer_peak);
  EXPECT_LE(edge_peak, 1.1);
  EXPECT_LE(layer_peak, 1.1);
}
