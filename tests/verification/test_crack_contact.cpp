// Contact of closed crack faces (fracture.contact, formulation.md §6 (50)): a plate cut through by
// a pre-crack across the load carries a compression as the uncut plate does, and nothing in
// tension; without contact (the paper's broken bonds) its faces pass through each other.
#include <gtest/gtest.h>

#include <cmath>

#include "muppm/solvers/simulation.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

// The quasi-static loaded plate (test::loaded_plate), cut at x = 0.1 m from edge to edge when `cut`.
test::Block plate(double traction, bool cut, bool contact) {
  test::Block b = test::loaded_plate(traction);
  if (cut)
    b.extra += fmt::format(
        "fracture:\n  energy_release_rate: 1.0e9\n  contact: {}\n  precracks:\n"
        "    - {{from: [0.1, -0.1], to: [0.1, 0.1]}}\n",
        contact ? "true" : "false");
  return b;
}

// The mean u_x of the last body column after the run.
double edge_displacement(const test::Block& b) {
  Simulation<2> sim(test::block_case(b));
  for (long k = 0; k < sim.total_steps(); ++k) sim.step(false);
  double sum = 0.0;
  int count = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i)
    if (std::abs(sim.cloud().position[i][0] - 0.1975) < 1e-6) sum += sim.state().displacement[i][0], ++count;
  return sum / count;
}

}  // namespace

TEST(CrackContact, ClosedCrackCarriesCompressionAsTheUncutPlate) {
  const double uncut = edge_displacement(plate(-1.0e6, false, false));
  const double with_contact = edge_displacement(plate(-1.0e6, true, true));
  const double without = edge_displacement(plate(-1.0e6, true, false));
  std::printf("edge u_x under -1 MPa: uncut %.4g m, cut with contact %.4g m (%.3f x), without %.4g m (%.1f x)\n", uncut,
              with_contact, with_contact / uncut, without, without / uncut);
  EXPECT_LT(uncut, 0.0);
  EXPECT_NEAR(with_contact / uncut, 1.0, 0.1);
  EXPECT_GT(without / uncut, 3.0);  // the faces pass through each other
}

TEST(CrackContact, OpenCrackCarriesNothing) {
  // Under tension the cut plate's far part is a free body pulled away: contact must not hold it.
  const double uncut = edge_displacement(plate(1.0e6, false, false));
  const double with_contact = edge_displacement(plate(1.0e6, true, true));
  const double without = edge_displacement(plate(1.0e6, true, false));
  std::printf("edge u_x under +1 MPa: uncut %.4g m, cut with contact %.4g m, without %.4g m\n", uncut, with_contact, without);
  EXPECT_GT(with_contact / uncut, 3.0);
  // The same free flight within 10 % (measured 4.6 %: the far part contracts sideways as it is
  // pulled, and the few broken bonds that cross the cut steeply are briefly compressed).
  EXPECT_NEAR(with_contact / without, 1.0, 0.1);
}
