// V5: energy balance of explicit dynamics without damage over 5000 steps: a free body keeps its
// energy, and a loaded body's kinetic + stored energy equals the work of its loads.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/fields.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

template <int Dim>
void smooth_velocity(Simulation<Dim>& sim) {
  const double pi = std::numbers::pi;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    const auto& x = sim.cloud().position[i];
    for (int a = 0; a < Dim; ++a) {
      const double L = sim.spec().box.max[a];
      sim.state().velocity[i][a] = 0.1 * std::sin(pi * x[a] / L + 0.3 * a) * std::cos(pi * x[(a + 1) % Dim] / L);
    }
  }
}

// Energy balance over a run: the error e(t) = E(t) - E(0) - W(t), sampled every 10 steps.
// Central differences carry an error that oscillates with (omega dt)^2 without growing; the drift
// is the secular part: the mean error over the last 500 steps minus that over the first 500.
struct Balance {
  double drift = 0.0;      // relative to the energy scale
  double max_error = 0.0;  // largest |e|, relative, oscillation included
};

template <int Dim>
Balance energy_balance(Simulation<Dim>& sim, long steps) {
  const Energies e0 = sim.energies();
  const double E0 = e0.kinetic + e0.strain;
  double scale = std::abs(E0);
  std::vector<double> error;
  for (long k = 1; k <= steps; ++k) {
    const bool sample = k % 10 == 0;
    sim.step(sample);
    if (!sample) continue;
    const Energies e = sim.energies();
    scale = std::max(scale, std::abs(e.external_work) + std::abs(E0));
    error.push_back(e.kinetic + e.strain - E0 - e.external_work);
  }
  const std::size_t window = 50;
  double first = 0.0, last = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < window; ++k) {
    first += error[k] / window;
    last += error[error.size() - 1 - k] / window;
  }
  for (double e : error) worst = std::max(worst, std::abs(e));
  return {std::abs(last - first) / scale, worst / scale};
}

template <int Dim>
void free_body(int n) {
  test::Block b;
  b.dim = Dim;
  b.nx = b.ny = b.nz = n;
  b.end = 1.0;  // long enough for 5000 steps at the automatic step
  Simulation<Dim> sim(test::block_case(b));
  smooth_velocity(sim);
  sim.refresh(true);
  ASSERT_GT(sim.total_steps(), 5000);
  const Balance b5 = energy_balance(sim, 5000);
  std::printf("%d-D free body, 5000 steps: drift %.3e, largest error %.3e\n", Dim, b5.drift, b5.max_error);
  EXPECT_LT(b5.drift, 0.005);
}

}  // namespace

TEST(V5EnergyBalance, FreeBodyConservesEnergy2D) { free_body<2>(24); }
TEST(V5EnergyBalance, FreeBodyConservesEnergy3D) { free_body<3>(8); }

TEST(V5EnergyBalance, WorkOfTractionsAndPrescribedVelocityIsAccounted2D) {
  test::Block b;
  b.nx = 24;
  b.ny = 16;
  b.end = 1.0;
  b.extra = R"(boundaries:
  - face: top
    traction: {y: {function: ramp_hold, value: 2.0e6, ramp_time: 2.0e-4}}
  - face: bottom
    traction: {y: {function: ramp_hold, value: -2.0e6, ramp_time: 2.0e-4}}
  - face: right
    velocity: {x: {function: ramp_hold, value: 0.5, ramp_time: 3.0e-4}}
  - face: left
    displacement: {x: 0.0}
)";
  Simulation<2> sim(test::block_case(b));
  const Balance b5 = energy_balance(sim, 5000);
  const Energies e = sim.energies();
  std::printf("2-D loaded body, 5000 steps: drift %.3e, largest error %.3e (W = %.4g J)\n", b5.drift, b5.max_error,
              e.external_work);
  EXPECT_GT(e.external_work, 0.0);
  EXPECT_LT(b5.drift, 0.005);
  EXPECT_LT(b5.max_error, 0.005);
}

TEST(V5EnergyBalance, WorkOfTractionsIsAccounted3D) {
  test::Block b;
  b.dim = 3;
  b.nx = b.ny = b.nz = 8;
  b.end = 1.0;
  b.extra = R"(boundaries:
  - face: top
    traction: {y: {function: ramp_hold, value: 2.0e6, ramp_time: 2.0e-4}}
  - face: bottom
    displacement: {x: 0, y: 0, z: 0}
)";
  Simulation<3> sim(test::block_case(b));
  const Balance b5 = energy_balance(sim, 5000);
  std::printf("3-D loaded body, 5000 steps: drift %.3e, largest error %.3e\n", b5.drift, b5.max_error);
  EXPECT_GT(sim.energies().external_work, 0.0);
  EXPECT_LT(b5.drift, 0.005);
  EXPECT_LT(b5.max_error, 0.005);
}
