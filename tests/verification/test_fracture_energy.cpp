// V7: separating a bar across one plane dissipates G_cr x area (formulation.md §6, (45)).
// A bar whose mid-plane is pre-cracked all round a central ligament (2-D: two edge cracks; 3-D: a
// square window, so that no free surface lies within a horizon of the ligament) is pulled apart
// at both ends; only a band one horizon either side of the plane may fail, so the crack runs
// across the ligament. The energy lost by the time no intact bond crosses the plane (external work minus
// kinetic and stored energy) is compared with G_cr times the ligament area.
#include <gtest/gtest.h>

#include "muppm/parallel/processes.hpp"
#include "support/fields.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

// Each process looks at its own points' bonds (a dry distributed run's process holds no others),
// and the bar is separated when no process has an intact bond across the plane.
template <int Dim>
bool separated(const Simulation<Dim>& sim, double x_mid) {
  const auto& fam = sim.family();
  const auto& X = sim.cloud().position;
  const auto crosses = [&](Index i) {
    if (X[i][0] < x_mid)
      for (Index b = fam.begin(i); b < fam.end(i); ++b)
        if (sim.bonds().intact[b] && X[fam.neighbor[b]][0] > x_mid) return true;
    return false;
  };
  int crossing = 0;
  if (const PointExchange* exchange = sim.exchange()) {
    for (Index i : exchange->owned()) crossing = crossing || crosses(i);
  } else {
    for (Index i = 0; i < sim.cloud().size(); ++i) crossing = crossing || crosses(i);
  }
  return processes::largest(crossing) == 0;
}

template <int Dim>
void fracture_energy(double dx, double depth) {
  const double length = 0.1, height = 0.05, g_cr = 100.0, x_mid = 0.05, notch = 0.015;
  test::Block b;
  b.dim = Dim;
  b.dx = dx;
  b.nx = static_cast<int>(std::lround(length / dx));
  b.ny = static_cast<int>(std::lround(height / dx));
  b.nz = static_cast<int>(std::lround(depth / dx));
  b.end = 4e-3;
  const double band = b.factor * dx;
  std::string cracks;
  if (Dim == 2) {
    cracks = fmt::format("    - {{from: [{0}, -0.01], to: [{0}, {1}]}}\n    - {{from: [{0}, {2}], to: [{0}, 0.06]}}\n", x_mid,
                         notch, height - notch);
  } else {
    const double lo = notch, hi = height - notch, w = hi - lo;  // the ligament is [lo, hi]^2 in (y, z)
    cracks = fmt::format(
        "    - {{origin: [{0}, -0.01, -0.01], edge_a: [0, {1}, 0], edge_b: [0, 0, 0.1]}}\n"
        "    - {{origin: [{0}, {2}, -0.01], edge_a: [0, 0.1, 0], edge_b: [0, 0, 0.1]}}\n"
        "    - {{origin: [{0}, {3}, -0.01], edge_a: [0, {4}, 0], edge_b: [0, 0, {1}]}}\n"
        "    - {{origin: [{0}, {3}, {2}], edge_a: [0, {4}, 0], edge_b: [0, 0, 0.1]}}\n",
        x_mid, lo + 0.01, hi, lo, w);
  }
  b.extra = fmt::format(R"(regions:
  left_solid: {{box: {{min: [-1, -1{0}], max: [{1}, 1{2}]}}, no_fail: true}}
  right_solid: {{box: {{min: [{3}, -1{0}], max: [1, 1{2}]}}, no_fail: true}}
fracture:
  energy_release_rate: {4}
  precracks:
{5}boundaries:
  - face: left
    velocity: {{x: {{function: ramp_hold, value: -0.1, ramp_time: 2.0e-4}}}}
  - face: right
    velocity: {{x: {{function: ramp_hold, value: 0.1, ramp_time: 2.0e-4}}}}
)",
                        Dim == 3 ? ", -1" : "", x_mid - band - 1e-9, Dim == 3 ? ", 1" : "", x_mid + band + 1e-9, g_cr, cracks);
  Simulation<Dim> sim(test::block_case(b));
  const long precut = sim.broken_bonds();
  EXPECT_GT(precut, 0);
  EXPECT_FALSE(separated(sim, x_mid));
  while (!separated(sim, x_mid) && sim.steps_done() < sim.total_steps()) sim.step(false);
  ASSERT_TRUE(separated(sim, x_mid)) << "the bar did not separate";
  sim.refresh(true);
  const Energies e = sim.energies();
  const double lost = e.external_work - e.kinetic - e.strain;
  const double area = (height - 2 * notch) * (Dim == 2 ? 1.0 : height - 2 * notch);
  std::printf("%d-D: separated at t = %.3e s; energy lost %.4g J, G_cr x area %.4g J (%+.1f %%); bond-work sum %.4g J\n", Dim,
              sim.time(), lost, g_cr * area, 100 * (lost / (g_cr * area) - 1), e.dissipated);
  EXPECT_NEAR(lost / (g_cr * area), 1.0, 0.10);
}

}  // namespace

TEST(V7FractureEnergy, SeparatingABarDissipatesGcrTimesArea2D) { fracture_energy<2>(0.0025, 0.0); }
TEST(V7FractureEnergy, SeparatingABarDissipatesGcrTimesArea3D) { fracture_energy<3>(0.005, 0.05); }
