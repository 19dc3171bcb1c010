// The crack analysis of analysis/crack_metrics.cpp on hand-made damage patterns.
#include <gtest/gtest.h>

#include <cmath>

#include "muppm/analysis/crack_metrics.hpp"
#include "muppm/analysis/crack_pressures.hpp"
#include "support/fields.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

struct Plate {
  Simulation<2> sim;
  explicit Plate(const test::Block& b) : sim(test::block_case(b)) {}
  // Marks fractured the points within half a spacing of the path y = f(x) for x in [x0, x1].
  template <class F>
  void crack(double x0, double x1, F&& f) {
    auto& s = sim.state();
    for (Index i = 0; i < sim.cloud().size(); ++i) {
      const auto& x = sim.cloud().position[i];
      if (x[0] >= x0 && x[0] <= x1 && std::abs(x[1] - f(x[0])) <= 0.5 * sim.spec().spacing + 1e-12) s.fractured[i] = 1;
    }
  }
  CrackMetrics measure() const { return measure_cracks(sim.spec().grid(), sim.cloud(), sim.state()); }
};

test::Block plate() {
  test::Block b;
  b.nx = 100;
  b.ny = 40;
  b.dx = 0.01;
  return b;
}

}  // namespace

TEST(CrackMetrics, StraightCrackHasOneBandOneTipAndItsLength) {
  Plate p(plate());
  p.crack(0.0, 0.605, [](double) { return 0.205; });
  auto m = p.measure();
  EXPECT_EQ(m.branch_count, 1);
  ASSERT_EQ(m.tips.size(), 1u);  // the left end lies on the plate's edge: not a tip
  EXPECT_NEAR(m.tips[0].x, 0.605, 1e-9);
  EXPECT_NEAR(m.lead_x, 0.605, 1e-9);
  EXPECT_NEAR(m.length, 0.60, 1e-9);  // 61 columns, 60 links of one spacing
}

TEST(CrackMetrics, OneBranchingGivesTwoBandsAndTwoTips) {
  Plate p(plate());
  p.crack(0.0, 0.505, [](double) { return 0.205; });
  p.crack(0.505, 0.805, [](double x) { return 0.205 + 0.5 * (x - 0.505); });
  p.crack(0.505, 0.805, [](double x) { return 0.205 - 0.5 * (x - 0.505); });
  auto m = p.measure();
  EXPECT_EQ(m.branch_count, 2);
  EXPECT_EQ(m.tips.size(), 2u);
  EXPECT_NEAR(m.lead_x, 0.805, 1e-9);
  // Length: 0.5 m straight + two branches of 0.3 * sqrt(1 + 0.25) m (within the grid's staircase).
  EXPECT_NEAR(m.length, 0.5 + 2 * 0.3 * std::sqrt(1.25), 0.05);
}

TEST(CrackMetrics, SecondBranchingGivesThreeOrMoreBands) {
  Plate p(plate());
  p.crack(0.0, 0.405, [](double) { return 0.205; });
  p.crack(0.405, 0.905, [](double x) { return 0.205 + 0.35 * (x - 0.405); });
  p.crack(0.405, 0.905, [](double x) { return 0.205 - 0.35 * (x - 0.405); });
  p.crack(0.605, 0.905, [](double x) { return 0.205 + 0.35 * 0.2 - 0.1 * (x - 0.605); });  // off the upper branch
  auto m = p.measure();
  EXPECT_GE(m.branch_count, 3);
  EXPECT_EQ(m.tips.size(), 3u);
}

TEST(CrackMetrics, IsolatedSpotsAreNotCracks) {
  Plate p(plate());
  p.crack(0.30, 0.305, [](double) { return 0.105; });
  auto m = p.measure();
  EXPECT_FALSE(m.any);
  EXPECT_EQ(m.branch_count, 0);
  EXPECT_TRUE(m.tips.empty());
}

// A pressure field with a suction trough along the crack, a rise at the tip and a few saturated
// flank points: the medians read the trough and the rise, as a contour map does.
TEST(CrackPressures, MediansAtTheTipAlongThePathAndFarAway) {
  Plate p(plate());
  p.crack(0.0, 0.605, [](double) { return 0.205; });
  const auto m = p.measure();
  const auto& cloud = p.sim.cloud();
  const auto& fractured = p.sim.state().fractured;
  std::vector<double> pressure(cloud.size());
  const double horizon = p.sim.spec().horizon;
  long flank = 0;
  for (Index i = 0; i < cloud.size(); ++i) {
    const auto& x = cloud.position[i];
    const bool at_tip = std::hypot(x[0] - 0.605, x[1] - 0.205) <= horizon;
    pressure[i] = at_tip ? -20e3 : fractured[i] ? -90e3 : -50e3;
    if (fractured[i] && !at_tip && x[0] < 0.3 && flank++ % 5 == 0) pressure[i] = 20e6;  // saturated by compression
  }
  const auto cp = measure_crack_pressures(cloud, fractured, pressure, m.tips, horizon);
  EXPECT_GT(cp.tip_points, 0);
  EXPECT_GT(cp.path_points, 20);
  EXPECT_GT(cp.far_points, 100);
  EXPECT_DOUBLE_EQ(cp.tips, -20e3);
  EXPECT_DOUBLE_EQ(cp.path, -90e3);
  EXPECT_DOUBLE_EQ(cp.far, -50e3);
}

TEST(RayleighSpeed, MatchesTheKnownRatios) {
  // nu = 0.25: c_R / c_S = 0.9194; nu = 0.5 limit: 0.9553 (Achenbach).
  const double cs = 1.0;
  EXPECT_NEAR(rayleigh_speed(std::sqrt(3.0) * cs, cs) / cs, 0.91940, 1e-4);
  EXPECT_NEAR(rayleigh_speed(1e6 * cs, cs) / cs, 0.95531, 1e-4);
}
