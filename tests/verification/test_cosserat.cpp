// V6: Cosserat coupling. A uniform micro-rotation with u = 0 oscillates at sqrt(4 mu_c / I) at
// interior points; with mu_c = 0 it stays put; a rigid rotation with matching theta stays stress-free.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/fields.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

// A soft skeleton (mu, lambda << mu_c) keeps the edge disturbances slow, so the centre sees
// several periods of the pure micro-rotational oscillation.
template <int Dim>
test::Block soft_block(double mu_c) {
  test::Block b;
  b.dim = Dim;
  b.nx = b.ny = b.nz = (Dim == 2 ? 40 : 16);
  b.E = 2.5e8;
  b.nu = 0.25;
  b.mu_c = mu_c;
  b.safety = 0.25;
  b.end = 1.0;
  return b;
}

template <int Dim>
void oscillation_frequency() {
  Simulation<Dim> sim(test::block_case(soft_block<Dim>(1e9)));
  const double theta0 = 1e-3;
  for (Index i = 0; i < sim.cloud().size(); ++i) sim.state().micro_rotation[i].setConstant(theta0);
  sim.refresh(true);
  const Index centre = test::nearest_point(sim, test::box_center(sim));
  const double inertia = sim.spec().material.micro_inertia();
  const double omega = std::sqrt(4.0 * sim.spec().material.cosserat_shear / inertia);
  const double period = 2 * std::numbers::pi / omega;
  // Zero crossings of theta at the centre (at T/4, 3T/4, 5T/4) before the disturbance from the
  // free faces arrives.
  std::vector<double> crossings;
  double prev = theta0, prev_t = 0.0;
  while (sim.time() < 1.4 * period) {
    sim.step(false);
    const double now = sim.state().micro_rotation[centre][0];
    if ((prev > 0) != (now > 0)) crossings.push_back(prev_t + (sim.time() - prev_t) * prev / (prev - now));
    prev = now;
    prev_t = sim.time();
  }
  ASSERT_GE(crossings.size(), 3u);
  const double measured_period = 2.0 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  std::printf("%d-D: micro-rotation period %.4e s, theory %.4e s (%+.3f %%)\n", Dim, measured_period, period,
              100 * (measured_period / period - 1));
  EXPECT_NEAR(measured_period / period, 1.0, 0.02);
}

template <int Dim>
void no_cosserat_no_restoring() {
  Simulation<Dim> sim(test::block_case(soft_block<Dim>(0.0)));
  const double theta0 = 1e-3;
  for (Index i = 0; i < sim.cloud().size(); ++i) sim.state().micro_rotation[i].setConstant(theta0);
  sim.refresh(true);
  for (int k = 0; k < 200; ++k) sim.step(false);
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    ASSERT_LT((sim.state().micro_rotation[i].array() - theta0).abs().maxCoeff(), 1e-12 * theta0);
    ASSERT_LT(sim.state().displacement[i].norm(), 1e-15);
  }
}

template <int Dim>
void rigid_rotation_stays_stress_free() {
  Simulation<Dim> sim(test::block_case(soft_block<Dim>(1e9)));
  Rot<Dim> theta;
  theta.setConstant(1e-4);
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    sim.state().micro_rotation[i] = theta;
    sim.state().displacement[i] = cross(theta, sim.cloud().position[i]);
  }
  sim.refresh(true);
  for (int k = 0; k < 100; ++k) sim.step(false);
  sim.refresh(true);
  for (Index i = 0; i < sim.cloud().size(); ++i) ASSERT_LT(sim.state().stress[i].norm(), 1e-12 * 1e9 * 1e-4);
}

}  // namespace

TEST(V6Cosserat, UniformMicroRotationOscillatesAtCosseratFrequency2D) { oscillation_frequency<2>(); }
TEST(V6Cosserat, UniformMicroRotationOscillatesAtCosseratFrequency3D) { oscillation_frequency<3>(); }
TEST(V6Cosserat, WithoutCosseratShearRotationIsNotRestored2D) { no_cosserat_no_restoring<2>(); }
TEST(V6Cosserat, WithoutCosseratShearRotationIsNotRestored3D) { no_cosserat_no_restoring<3>(); }
TEST(V6Cosserat, RigidRotationWithMatchingThetaStaysStressFree2D) { rigid_rotation_stays_stress_free<2>(); }
TEST(V6Cosserat, RigidRotationWithMatchingThetaStaysStressFree3D) { rigid_rotation_stays_stress_free<3>(); }
