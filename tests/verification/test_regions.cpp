// Regions (docs/case-format.md, `regions`, `loads`, a boundary entry's `region`): the shapes select
// the points they should; a load on a region acts on its body points only; a face entry limited to a
// region puts its layer under that part of the face alone (an impact on part of a face).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "muppm/solvers/simulation.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

// A 40 x 20 block of 5 mm spacing (0.2 x 0.1 m) with the given regions and more.
test::Block block(const std::string& extra) {
  test::Block b;
  b.nx = 40;
  b.ny = 20;
  b.extra = extra;
  return b;
}

Index count_in(const Case& c, const Simulation<2>& sim, const std::string& name) {
  const Region* r = c.find_region(name);
  Index n = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i) n += r->contains(sim.cloud().position[i].data(), i, 2, 1e-12) ? 1 : 0;
  return n;
}

std::string case_error(const std::string& extra) {
  try {
    Simulation<2> sim(test::block_case(block(extra)));
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Regions, ShapesHoldTheirPoints) {
  const Case c =
      test::block_case(block("regions:\n"
                             "  disc: {cylinder: {center: [0.1, 0.05], radius: 0.02}}\n"
                             "  right_half: {half_space: {point: [0.1, 0], normal: [2, 0]}}\n"
                             "  three: {points: [7, 3, 5]}\n"
                             "  strip: {box: {min: [0, 0.04], max: [0.2, 0.06]}}\n"));
  Simulation<2> sim(c);
  const double dx = 0.005;
  // The disc's points: pi r^2 / dx^2 = 50.3 within a ring of cells.
  const double disc = std::numbers::pi * 0.02 * 0.02 / (dx * dx);
  EXPECT_NEAR(count_in(c, sim, "disc"), disc, 2.0 * std::numbers::pi * 0.02 / dx);
  EXPECT_EQ(count_in(c, sim, "right_half"), 20 * 20);  // x >= 0.1: 20 columns of 20 rows (no layers here)
  EXPECT_EQ(count_in(c, sim, "three"), 3);
  EXPECT_EQ(count_in(c, sim, "strip"), 40 * 4);  // rows at y = 0.0425 ... 0.0575
}

TEST(Regions, CylinderIn3DAndItsLength) {
  test::Block b = block("regions:\n  rod: {cylinder: {center: [0.025, 0.025, 0.025], radius: 0.011, axis: x, length: 0.02}}\n");
  b.dim = 3;
  b.nx = b.ny = b.nz = 10;
  const Case c = test::block_case(b);
  const Region& rod = *c.find_region("rod");
  const double inside[3] = {0.034, 0.03, 0.03}, too_long[3] = {0.037, 0.025, 0.025}, too_wide[3] = {0.025, 0.025, 0.037};
  EXPECT_TRUE(rod.contains(inside, -1, 3));
  EXPECT_FALSE(rod.contains(too_long, -1, 3));  // 0.012 along x > length / 2
  EXPECT_FALSE(rod.contains(too_wide, -1, 3));  // 0.012 from the axis > radius
}

// A face entry with a region: the layer lies under that part of the face alone, and its velocity
// pushes the body there (an impact on part of the top face) and nowhere else.
TEST(Regions, FaceEntryCoversItsPartOfTheFace) {
  test::Block b = block(
      "regions:\n  pad: {box: {min: [0.08, 0.09], max: [0.12, 0.1]}}\n"
      "boundaries:\n  - {face: top, region: pad, velocity: {y: -1.0}}\n  - {face: bottom, displacement: {x: 0, y: 0}}\n");
  b.end = 3e-5;  // the P wave (about 1600 m/s) runs 0.05 m: not to the far edge, 0.08 m from the pad
  const Case c = test::block_case(b);
  Simulation<2> sim(c);
  Index top_layer = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    if (sim.cloud().layer[i] != 0) continue;
    ++top_layer;
    EXPECT_GE(sim.cloud().position[i][0], 0.08);
    EXPECT_LE(sim.cloud().position[i][0], 0.12);
  }
  EXPECT_EQ(top_layer, 8 * 3);  // 8 columns under the pad, 3 rows (horizon 3 dx)
  for (long k = 0; k < sim.total_steps(); ++k) sim.step(false);
  double under = 0.0, aside = 0.0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    const auto& x = sim.cloud().position[i];
    if (!sim.cloud().in_body(i) || std::abs(x[1] - 0.0975) > 1e-9) continue;
    if (std::abs(x[0] - 0.1025) < 1e-9) under = sim.state().displacement[i][1];
    if (std::abs(x[0] - 0.0025) < 1e-9) aside = sim.state().displacement[i][1];
  }
  std::printf("top row after %.3g s: u_y under the pad %.4g m, at the far edge %.4g m\n", sim.time(), under, aside);
  EXPECT_LT(under, -0.3 * sim.time());                 // the pad moves at 1 m/s: the row under it follows
  EXPECT_LT(std::abs(aside), 0.01 * std::abs(under));  // the wave has not reached the edge
}

// A body force on every body point is gravity by another name (dry: b = rho_dry g).
TEST(Regions, BodyForceOnAllIsGravity) {
  const double g = -9.81e4;  // large, for a displacement far above round-off in 1e-4 s
  test::Block with_gravity = block(fmt::format("gravity: [0, {}]\n", g));
  test::Block with_load = block(fmt::format("loads:\n  - {{body_force: {{y: {}}}}}\n", 2000 * (1 - 0.2) * g));
  Simulation<2> a(test::block_case(with_gravity)), b(test::block_case(with_load));
  for (long k = 0; k < a.total_steps(); ++k) a.step(false), b.step(false);
  double largest = 0.0, difference = 0.0;
  for (Index i = 0; i < a.cloud().size(); ++i) {
    largest = std::max(largest, a.state().displacement[i].norm());
    difference = std::max(difference, (a.state().displacement[i] - b.state().displacement[i]).norm());
  }
  EXPECT_GT(largest, 1e-6);
  EXPECT_LT(difference, 1e-12 * largest);
}

// A velocity on a region's body points: they move at it exactly, the rest of the body does not.
TEST(Regions, PrescribedVelocityOnBodyPoints) {
  test::Block b = block(
      "regions:\n  core: {cylinder: {center: [0.1, 0.05], radius: 0.012}}\n"
      "loads:\n  - {region: core, velocity: {x: 2.0}}\n");
  b.end = 3e-5;  // the waves from the core do not reach the corners
  const Case c = test::block_case(b);
  Simulation<2> sim(c);
  for (long k = 0; k < sim.total_steps(); ++k) sim.step(false);
  const Region& core = *c.find_region("core");
  int inside = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    if (!core.contains(sim.cloud().position[i].data(), i, 2, 1e-12)) continue;
    ++inside;
    EXPECT_NEAR(sim.state().displacement[i][0], 2.0 * sim.time(), 1e-12);
    EXPECT_NEAR(sim.state().velocity[i][0], 2.0, 1e-9);
  }
  EXPECT_GT(inside, 10);
  EXPECT_LT(std::abs(sim.state().displacement[0][0]), 1e-3 * 2.0 * sim.time());  // a corner far away
}

// A pressure on a region's body points holds them at it, and the water flows out from there.
TEST(Regions, PrescribedPressureOnBodyPoints) {
  test::Block b = block(
      "fluid:\n  water: {density: 1000, viscosity: 1.0e-3, bulk_modulus: 2.2e9}\n"
      "  permeability: 1.0e-14\n  retention: {model: saturated}\n"
      "regions:\n  well: {cylinder: {center: [0.1, 0.05], radius: 0.008}}\n"
      "loads:\n  - {region: well, pressure: 1.0e5}\n");
  b.end = 1e-3;
  const Case c = test::block_case(b);
  Simulation<2> sim(c);
  for (long k = 0; k < sim.total_steps(); ++k) sim.step(false);
  const auto& p = sim.fluid()->state().pressure;
  const Region& well = *c.find_region("well");
  double next = 0.0, far = 0.0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    const auto& x = sim.cloud().position[i];
    if (well.contains(x.data(), i, 2, 1e-12)) {
      EXPECT_EQ(p[i], 1.0e5);
    }
    if (std::abs(x[0] - 0.1125) < 1e-9 && std::abs(x[1] - 0.0525) < 1e-9) next = p[i];
    if (std::abs(x[0] - 0.0025) < 1e-9 && std::abs(x[1] - 0.0025) < 1e-9) far = p[i];
  }
  std::printf("pressure after %.3g s: beside the well %.4g Pa, in a far corner %.4g Pa\n", sim.time(), next, far);
  EXPECT_GT(next, 1.0e3);                // the water flows out of the well (measured 3.3 kPa 4.7 mm from its edge)
  EXPECT_LT(std::abs(far), 0.1 * next);  // consolidation coefficient k M / mu ~ 0.1 m^2/s: 1 cm in 1e-3 s
}

TEST(Regions, ErrorsNameTheKey) {
  EXPECT_NE(case_error("regions:\n  far: {box: {min: [1, 1], max: [2, 2]}}\nloads:\n  - {region: far, velocity: {x: 1}}\n")
                .find("loads[0].region: the region 'far' holds no body point"),
            std::string::npos);
  EXPECT_NE(case_error("regions:\n  ids: {points: [1, 100000]}\ninitial:\n  - {region: ids, velocity: [1, 0]}\n")
                .find("regions.ids.points: point id 100000 is beyond the case's"),
            std::string::npos);
  EXPECT_NE(case_error("regions:\n  pad: {box: {min: [0.5, 0.5], max: [0.6, 0.6]}}\n"
                       "boundaries:\n  - {face: top, region: pad, velocity: {y: -1}}\n")
                .find("boundaries[0].region: the region 'pad' holds no part of the face 'top'"),
            std::string::npos);
  EXPECT_THROW(test::block_case(block("regions:\n  two: {box: {min: [0, 0], max: [1, 1]}, points: [1]}\n")), CaseError);
  EXPECT_THROW(test::block_case(block("boundaries:\n  - {face: top, velocity: {y: -1}}\n  - {face: top, traction: {x: 1}}\n")),
               CaseError);
}
