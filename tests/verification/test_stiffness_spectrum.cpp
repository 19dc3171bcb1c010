// V3 (no spurious zero-energy modes) on the assembled stiffness of a small patch, its symmetry
// (the forces and moments derive from one stored energy), and the stable step bound (§8) checked
// against the largest eigenfrequency of the same operator.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "support/fields.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

template <int Dim>
constexpr int dofs_per_point = Dim + DimTraits<Dim>::rot;

template <int Dim>
void set_dof(SolidState<Dim>& s, Index i, int d, double value) {
  if (d < Dim)
    s.displacement[i][d] = value;
  else
    s.micro_rotation[i][d - Dim] = value;
}

template <int Dim>
double generalized_force(const SolidState<Dim>& s, Index i, int d) {
  return d < Dim ? s.force[i][d] : s.moment[i][d - Dim];
}

// K = -dF/dq by central differences (exact for the linear part; the quadratic term of Y cancels).
template <int Dim>
Eigen::MatrixXd stiffness(Simulation<Dim>& sim) {
  const Index n = sim.cloud().size();
  const int p = dofs_per_point<Dim>;
  const int size = n * p;
  Eigen::MatrixXd K(size, size);
  const double h = 1e-7;
  auto& s = sim.state();
  for (int col = 0; col < size; ++col) {
    const Index i = col / p;
    const int d = col % p;
    Eigen::VectorXd fp(size), fm(size);
    for (double sign : {1.0, -1.0}) {
      set_dof(s, i, d, sign * h);
      sim.refresh(false);
      auto& f = sign > 0 ? fp : fm;
      for (int row = 0; row < size; ++row) f[row] = generalized_force(s, row / p, row % p);
    }
    set_dof(s, i, d, 0.0);
    K.col(col) = -(fp - fm) / (2 * h);
  }
  return K;
}

template <int Dim>
test::Block patch(double G, int n) {
  test::Block b;
  b.dim = Dim;
  b.nx = b.ny = b.nz = n;
  b.G = G;
  return b;
}

struct Spectrum {
  int zero_modes = 0;
  double first_deformation_ratio = 0.0;  // smallest non-rigid eigenvalue / largest
};

template <int Dim>
Spectrum spectrum(double G, int n) {
  Simulation<Dim> sim(test::block_case(patch<Dim>(G, n)));
  Eigen::MatrixXd K = stiffness(sim);
  // Make the rotational DOFs comparable with the translational ones (scale by the spacing).
  const int p = dofs_per_point<Dim>;
  Eigen::VectorXd scale(K.rows());
  for (int r = 0; r < K.rows(); ++r) scale[r] = (r % p) < Dim ? 1.0 : 1.0 / sim.spec().spacing;
  Eigen::MatrixXd Ks = scale.asDiagonal() * K * scale.asDiagonal();
  EXPECT_LT((Ks - Ks.transpose()).norm(), 1e-7 * Ks.norm()) << "stiffness is not symmetric";
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (Ks + Ks.transpose()), Eigen::EigenvaluesOnly);
  const auto& ev = eig.eigenvalues();
  EXPECT_GT(ev.minCoeff(), -1e-8 * ev.maxCoeff()) << "stiffness is not positive semi-definite";
  Spectrum result;
  for (int k = 0; k < ev.size(); ++k) result.zero_modes += std::abs(ev[k]) < 1e-9 * ev.maxCoeff() ? 1 : 0;
  const int rigid = Dim == 2 ? 3 : 6;
  result.first_deformation_ratio = ev[rigid] / ev.maxCoeff();  // eigenvalues ascend
  return result;
}

template <int Dim>
void stable_step_is_conservative(double G, double mu_c, int n) {
  auto b = patch<Dim>(G, n);
  b.mu_c = mu_c;
  Simulation<Dim> sim(test::block_case(b));
  Eigen::MatrixXd K = stiffness(sim);
  const int p = dofs_per_point<Dim>;
  Eigen::VectorXd inv_sqrt_mass(K.rows());
  for (int r = 0; r < K.rows(); ++r) {
    const Index i = r / p;
    inv_sqrt_mass[r] = 1.0 / std::sqrt((r % p) < Dim ? sim.state().mass[i] : sim.state().inertia[i]);
  }
  Eigen::MatrixXd A = inv_sqrt_mass.asDiagonal() * K * inv_sqrt_mass.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (A + A.transpose()), Eigen::EigenvaluesOnly);
  const double omega_max = std::sqrt(eig.eigenvalues().maxCoeff());
  const double dt_true = 2.0 / omega_max;  // central differences are stable for omega dt <= 2
  const double dt_bound = sim.stable_step().value();
  ::testing::Test::RecordProperty("dt_bound_over_true", std::to_string(dt_bound / dt_true));
  EXPECT_LE(dt_bound, dt_true) << "the bound allows an unstable step";
  EXPECT_GE(dt_bound, 0.3 * dt_true) << "the bound is needlessly small";
  std::printf("dim %d G %.2f mu_c %.2g: dt_bound / dt_true = %.3f\n", Dim, G, mu_c, dt_bound / dt_true);
}

// Rigid modes: two translations + a rigid rotation with matching theta (2-D); 3 + 3 in 3-D.
// Without stabilization the checkerboard family of modes is nearly free (only the patch's
// boundary holds it), so the softest deformation mode drops by orders of magnitude.
template <int Dim>
void only_rigid_modes_are_free(int n) {
  auto stabilized = spectrum<Dim>(0.5, n);
  auto bare = spectrum<Dim>(0.0, n);
  std::printf("%d-D softest deformation / stiffest: G=0.5 %.3e, G=0 %.3e\n", Dim, stabilized.first_deformation_ratio,
              bare.first_deformation_ratio);
  EXPECT_EQ(stabilized.zero_modes, Dim == 2 ? 3 : 6);
  EXPECT_GT(stabilized.first_deformation_ratio, 1e-4);
  EXPECT_LT(bare.first_deformation_ratio, 0.1 * stabilized.first_deformation_ratio);
}

}  // namespace

TEST(V3StiffnessSpectrum, OnlyRigidModesAreFree2D) { only_rigid_modes_are_free<2>(10); }
TEST(V3StiffnessSpectrum, OnlyRigidModesAreFree3D) { only_rigid_modes_are_free<3>(5); }

TEST(StableStep, SillingAskariBoundIsConservative2D) {
  stable_step_is_conservative<2>(0.5, 1e9, 10);
  stable_step_is_conservative<2>(0.0, 0.0, 10);
  stable_step_is_conservative<2>(1.0, 5e9, 10);
}

TEST(StableStep, SillingAskariBoundIsConservative3D) {
  stable_step_is_conservative<3>(0.5, 1e9, 6);
  stable_step_is_conservative<3>(1.0, 5e9, 6);
}
