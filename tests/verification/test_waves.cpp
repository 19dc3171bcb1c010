// V4: P- and S-wave speeds of the dry micropolar solid, 2-D and 3-D, against sqrt((lambda+2mu)/rho)
// and sqrt(mu/rho) (long waves: the Cosserat correction, mu l^2 k^2 / 8 mu_c, stays below 1 %).
#include <gtest/gtest.h>

#include <cmath>

#include "support/fields.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

struct WaveSetup {
  double dx, length, x0, width, t1, t2;
};

template <int Dim>
double pulse_speed(int polarization, const WaveSetup& w) {
  test::Block b;
  b.dim = Dim;
  b.dx = w.dx;
  b.nx = static_cast<int>(std::lround(w.length / w.dx));
  b.ny = b.nz = 3;
  b.end = w.t2;
  // Lateral faces: boundary layers that hold every component but the polarization, so the
  // interior carries a plane wave (uniaxial strain for P, simple shear for S).
  std::string holds;
  for (int a = 0; a < Dim; ++a)
    if (a != polarization) holds += fmt::format("{}{}: 0", holds.empty() ? "" : ", ", "xyz"[a]);
  b.extra = "boundaries:\n";
  for (std::string face :
       Dim == 2 ? std::vector<std::string>{"bottom", "top"} : std::vector<std::string>{"bottom", "top", "back", "front"})
    b.extra += fmt::format("  - face: {}\n    displacement: {{{}}}\n", face, holds);
  Simulation<Dim> sim(test::block_case(b));
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    const double s = (sim.cloud().position[i][0] - w.x0) / w.width;
    sim.state().velocity[i][polarization] = 0.01 * std::exp(-s * s);
  }
  // Centroid of the right-going pulse, weighted by the polarized velocity squared.
  auto centroid = [&]() {
    double sum = 0.0, moment = 0.0;
    for (Index i = 0; i < sim.cloud().size(); ++i) {
      const double x = sim.cloud().position[i][0];
      if (!sim.cloud().in_body(i) || x < w.x0) continue;
      const double v2 = std::pow(sim.state().velocity[i][polarization], 2);
      sum += v2;
      moment += v2 * x;
    }
    return moment / sum;
  };
  double x1 = 0.0, t1 = 0.0;
  while (sim.time() < w.t1) sim.step(false);
  x1 = centroid();
  t1 = sim.time();
  while (sim.steps_done() < sim.total_steps()) sim.step(false);
  return (centroid() - x1) / (sim.time() - t1);
}

template <int Dim>
void check_speeds(const WaveSetup& p, const WaveSetup& s) {
  test::Block b;
  b.dim = Dim;
  Case c = test::block_case(b);
  const auto& m = c.material;
  const double cp = std::sqrt(m.p_wave_modulus() / m.dry_density());
  const double cs = std::sqrt(m.shear / m.dry_density());
  const double measured_p = pulse_speed<Dim>(0, p);
  const double measured_s = pulse_speed<Dim>(1, s);
  std::printf("%d-D: P %.1f m/s (theory %.1f, %+.2f %%), S %.1f m/s (theory %.1f, %+.2f %%)\n", Dim, measured_p, cp,
              100 * (measured_p / cp - 1), measured_s, cs, 100 * (measured_s / cs - 1));
  EXPECT_NEAR(measured_p / cp, 1.0, 0.03);
  EXPECT_NEAR(measured_s / cs, 1.0, 0.03);
}

}  // namespace

TEST(V4ElasticWaves, PAndSWaveSpeeds2D) {
  check_speeds<2>({0.005, 1.2, 0.6, 0.05, 1.0e-4, 2.5e-4}, {0.005, 1.2, 0.6, 0.05, 1.0e-4, 3.0e-4});
}

TEST(V4ElasticWaves, PAndSWaveSpeeds3D) {
  check_speeds<3>({0.01, 2.0, 0.6, 0.1, 1.5e-4, 5.0e-4}, {0.01, 2.0, 0.6, 0.1, 1.5e-4, 6.0e-4});
}

// The boundary layers transmit the loads they carry (formulation.md §7): a traction sigma on a
// face sends a plane stress wave of amplitude sigma into a wide plate (uniaxial strain at its
// centre until the release waves from the free sides arrive), and a face pulled at speed v0 sends
// one of amplitude rho c_p v0 (the acoustic impedance). Both are averaged over a band the front
// (smoothed by a 30 us ramp) has fully passed at 100 us.
namespace {

// Mean sigma_yy over the band y_lo < y < y_hi around the plate's centre line.
double stress_behind_front(const std::string& load, double y_lo, double y_hi) {
  test::Block b;
  b.nx = 120;  // 0.6 m wide: the side release waves reach the centre after 160 us
  b.ny = 60;   // 0.3 m tall
  b.end = 1.0e-4;
  b.extra = "boundaries:\n" + load;
  Simulation<2> sim(test::block_case(b));
  while (sim.steps_done() < sim.total_steps()) sim.step(false);
  double sum = 0.0;
  int count = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    const auto& x = sim.cloud().position[i];
    if (sim.cloud().in_body(i) && x[1] > y_lo && x[1] < y_hi && std::abs(x[0] - 0.3) < 0.05) {
      sum += sim.state().stress[i](1, 1);
      ++count;
    }
  }
  return sum / count;
}

}  // namespace

TEST(BoundaryLayers, TractionLayerTransmitsTheAppliedStress) {
  const double sigma = 1.0e6;
  const double measured = stress_behind_front(
      "  - face: top\n    traction: {y: {function: ramp_hold, value: 1.0e6, ramp_time: 3.0e-5}}\n", 0.19, 0.27);
  std::printf("traction 1 MPa on top: stress behind the front %.4g Pa (%+.2f %%)\n", measured, 100 * (measured / sigma - 1));
  EXPECT_NEAR(measured / sigma, 1.0, 0.03);
}

TEST(BoundaryLayers, VelocityLayerLaunchesTheImpedanceStress) {
  test::Block b;
  const auto m = test::block_case(b).material;
  const double v0 = 0.1;
  const double expected = m.dry_density() * std::sqrt(m.p_wave_modulus() / m.dry_density()) * v0;
  const double measured = stress_behind_front(
      "  - face: bottom\n    velocity: {y: {function: ramp_hold, value: -0.1, ramp_time: 3.0e-5}}\n", 0.03, 0.11);
  std::printf("bottom pulled at 0.1 m/s: stress behind the front %.4g Pa, rho c_p v0 = %.4g Pa (%+.2f %%)\n", measured, expected,
              100 * (measured / expected - 1));
  EXPECT_NEAR(measured / expected, 1.0, 0.03);
}
