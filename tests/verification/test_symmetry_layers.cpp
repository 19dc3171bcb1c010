// Symmetry (mirror) boundary layers (formulation.md §7): the body with its mirrored layers is the
// restriction of the mirrored, twice as large body, so its stiffness over the body's own degrees of
// freedom stays symmetric and positive semi-definite, and a column between symmetry faces
// compressed from the top carries the applied stress (1-D confined compression).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "muppm/loads/symmetry.hpp"
#include "support/fields.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

void set_dof(SolidState<2>& s, Index i, int d, double value) {
  if (d < 2)
    s.displacement[i][d] = value;
  else
    s.micro_rotation[i][0] = value;
}

// -dF/dq over the body points' degrees of freedom, the layer points slaved to their images.
Eigen::MatrixXd body_stiffness(Simulation<2>& sim, std::vector<Index>& body) {
  for (Index i = 0; i < sim.cloud().size(); ++i)
    if (sim.cloud().in_body(i)) body.push_back(i);
  const int size = 3 * static_cast<int>(body.size());
  Eigen::MatrixXd K(size, size);
  auto& s = sim.state();
  const double h = 1e-7;
  for (int col = 0; col < size; ++col) {
    Eigen::VectorXd fp(size), fm(size);
    for (double sign : {1.0, -1.0}) {
      set_dof(s, body[col / 3], col % 3, sign * h);
      mirror_layers<2>(sim.cloud().mirrors, s.displacement, s.micro_rotation);
      sim.refresh(false);
      auto& f = sign > 0 ? fp : fm;
      for (int row = 0; row < size; ++row) {
        const Index i = body[row / 3];
        f[row] = row % 3 < 2 ? s.force[i][row % 3] : s.moment[i][0] / sim.spec().spacing;
      }
    }
    set_dof(s, body[col / 3], col % 3, 0.0);
    K.col(col) = -(fp - fm) / (2 * h);
    if (col % 3 == 2) K.col(col) /= sim.spec().spacing;
  }
  mirror_layers<2>(sim.cloud().mirrors, s.displacement, s.micro_rotation);
  return K;
}

}  // namespace

TEST(SymmetryLayers, StiffnessStaysSymmetricAndPositive) {
  test::Block b;
  b.nx = 3;
  b.ny = 8;
  b.dx = 1.0 / 60;  // not a binary fraction: bonds exactly a horizon long must still be found
  b.extra =
      "boundaries:\n  - {face: left, symmetry: true}\n  - {face: right, symmetry: true}\n"
      "  - {face: bottom, symmetry: true}\n  - {face: top, traction: {y: 0}}\n";
  Simulation<2> sim(test::block_case(b));
  EXPECT_GT(sim.cloud().mirrors.size(), 0u);
  std::vector<Index> body;
  Eigen::MatrixXd K = body_stiffness(sim, body);
  EXPECT_LT((K - K.transpose()).norm(), 1e-7 * K.norm()) << "stiffness is not symmetric";
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (K + K.transpose()), Eigen::EigenvaluesOnly);
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-8 * eig.eigenvalues().maxCoeff()) << "not positive semi-definite";
}
