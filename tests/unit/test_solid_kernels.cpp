// V1 (patch test), V2 (rigid motion) and V3 (checkerboard modes) of validation.md, and the
// shape-tensor conditioning threshold of formulation.md §2.
#include <gtest/gtest.h>

#include "support/fields.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

template <int Dim>
struct Linear {
  Mat<Dim> H;  // u = H X + c
  Vec<Dim> c;
  Rot<Dim> theta0;  // theta = theta0 + g X
  RotMat<Dim> g;
};

template <int Dim>
Linear<Dim> sample_field(bool symmetric_h) {
  Linear<Dim> f;
  f.H = Mat<Dim>::Zero();
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) f.H(a, b) = 1e-3 * (1.0 + a + 2.0 * b) * (a == b ? 1.0 : 0.3);
  if (symmetric_h) f.H = 0.5 * (f.H + f.H.transpose()).eval();
  f.c.setConstant(2e-4);
  for (int k = 0; k < DimTraits<Dim>::rot; ++k) f.theta0[k] = 3e-4 * (k + 1);
  for (int k = 0; k < DimTraits<Dim>::rot; ++k)
    for (int b = 0; b < Dim; ++b) f.g(k, b) = 0.02 * (1.0 + k - 0.5 * b);
  return f;
}

template <int Dim>
void set_linear(Simulation<Dim>& sim, const Linear<Dim>& f) {
  auto& s = sim.state();
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    const Vec<Dim>& x = sim.cloud().position[i];
    s.displacement[i] = f.H * x + f.c;
    s.micro_rotation[i] = f.theta0 + f.g * x;
  }
  sim.refresh(true);
}

template <int Dim>
test::Block block(double mu_c) {
  test::Block b;
  b.dim = Dim;
  b.nx = b.ny = b.nz = (Dim == 2 ? 16 : 14);
  b.mu_c = mu_c;
  return b;
}

// Scale of one point's force: |sigma| V / dx, summed over ~bonds terms.
template <int Dim>
double force_scale(const Simulation<Dim>& sim, Index i) {
  return sim.state().stress[i].norm() * sim.cloud().volume[i] / sim.spec().spacing;
}

template <int Dim>
void patch_test(double mu_c) {
  Simulation<Dim> sim(test::block_case(block<Dim>(mu_c)));
  const auto f = sample_field<Dim>(true);
  set_linear(sim, f);
  const auto& s = sim.state();
  int checked = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    if (!test::interior(sim, i)) continue;  // a horizon inside: exact kinematics
    ++checked;
    const Mat<Dim> eps_exact = f.H - skew(s.micro_rotation[i]);  // (17) on u = HX + c, theta linear
    EXPECT_LT((s.strain[i] - eps_exact).norm(), 1e-10 * eps_exact.norm()) << i;
    EXPECT_LT((s.wryness[i] - f.g).norm(), 1e-10 * f.g.norm()) << i;
    // Net force = V div(sigma); the only varying part is -2 mu_c W(theta(X)): div_a = 2 mu_c e_abk g_kb.
    Vec<Dim> div = Vec<Dim>::Zero();
    if constexpr (Dim == 2)
      div = 2.0 * mu_c * Vec<2>(f.g(0, 1), -f.g(0, 0));
    else
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          for (int k = 0; k < 3; ++k) {
            const double e = (a == b || b == k || a == k) ? 0.0 : (((a + 1) % 3 == b) ? 1.0 : -1.0);
            div[a] += 2.0 * mu_c * e * f.g(k, b);
          }
    if (!test::interior(sim, i, 2.0)) continue;  // two horizons inside: every neighbour exact too
    const double scale = force_scale(sim, i);
    EXPECT_LT((s.force[i] - sim.cloud().volume[i] * div).norm(), 1e-10 * scale) << i;
    if (mu_c == 0.0) {
      EXPECT_LT(s.moment[i].norm(), 1e-10 * scale * sim.spec().spacing) << i;
    }
  }
  EXPECT_GT(checked, 10);
}

}  // namespace

TEST(V1PatchTest, AffineDisplacementLinearRotation2D) { patch_test<2>(0.0); }
TEST(V1PatchTest, AffineDisplacementLinearRotation3D) { patch_test<3>(0.0); }
TEST(V1PatchTest, CosseratForceIsDivergenceOfStress2D) { patch_test<2>(1e9); }
TEST(V1PatchTest, CosseratForceIsDivergenceOfStress3D) { patch_test<3>(1e9); }

TEST(V1PatchTest, NonSymmetricGradientWithMatchingRotation) {
  Simulation<2> sim(test::block_case(block<2>(1e9)));
  auto f = sample_field<2>(false);
  f.g.setZero();
  f.theta0[0] = 0.5 * (f.H(1, 0) - f.H(0, 1));  // the rotation of the skew part of H
  set_linear(sim, f);
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    if (!test::interior(sim, i)) continue;
    const auto& e = sim.state().strain[i];
    EXPECT_LT(std::abs(e(0, 1) - e(1, 0)), 1e-12);  // matching theta: symmetric strain
    if (test::interior(sim, i, 2.0)) {
      EXPECT_LT(sim.state().force[i].norm(), 1e-10 * force_scale(sim, i));
    }
  }
}

template <int Dim>
void rigid_motion_test() {
  Simulation<Dim> sim(test::block_case(block<Dim>(1e9)));
  Linear<Dim> f;
  f.c.setConstant(1e-3);
  for (int k = 0; k < DimTraits<Dim>::rot; ++k) f.theta0[k] = 2e-4 * (k + 1);
  f.H = skew(f.theta0);  // u = theta0 x X + c
  f.g.setZero();
  set_linear(sim, f);
  const auto& s = sim.state();
  const double typical = 1e9 * 2e-4 * sim.cloud().volume[0] / sim.spec().spacing;
  for (Index i = 0; i < sim.cloud().size(); ++i) {  // every point, boundary included
    EXPECT_LT(s.strain[i].norm(), 1e-14);
    EXPECT_LT(s.wryness[i].norm(), 1e-14);
    EXPECT_LT(s.force[i].norm(), 1e-12 * typical);
    EXPECT_LT(s.moment[i].norm(), 1e-12 * typical * sim.spec().spacing);
    EXPECT_LT(s.energy_density[i], 1e-20);
  }
}

TEST(V2RigidMotion, TranslationAndRotationAreStressFree2D) { rigid_motion_test<2>(); }
TEST(V2RigidMotion, TranslationAndRotationAreStressFree3D) { rigid_motion_test<3>(); }

namespace {

template <int Dim>
int parity(const Simulation<Dim>& sim, Index i) {
  int p = 0;
  for (int a = 0; a < Dim; ++a) p += static_cast<int>(std::lround(sim.cloud().position[i][a] / sim.spec().spacing - 0.5));
  return p % 2 == 0 ? 1 : -1;
}

struct CheckerboardResult {
  double max_interior_energy = 0.0;
  double min_restoring = 1e300;  // min over interior points of -(f . u) / |u|^2 (positive: restoring)
};

template <int Dim>
CheckerboardResult checkerboard(double G, double mu_c, bool rotation) {
  auto b = block<Dim>(mu_c);
  b.G = G;
  Simulation<Dim> sim(test::block_case(b));
  auto& s = sim.state();
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    if (rotation)
      s.micro_rotation[i].setConstant(1e-3 * parity(sim, i));
    else
      s.displacement[i].setConstant(1e-6 * parity(sim, i));
  }
  sim.refresh(true);
  CheckerboardResult r;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    if (!test::interior(sim, i)) continue;
    r.max_interior_energy = std::max(r.max_interior_energy, s.energy_density[i]);
    const double work = rotation ? s.moment[i].dot(s.micro_rotation[i]) / s.micro_rotation[i].squaredNorm()
                                 : s.force[i].dot(s.displacement[i]) / s.displacement[i].squaredNorm();
    r.min_restoring = std::min(r.min_restoring, -work);
  }
  return r;
}

}  // namespace

template <int Dim>
void checkerboard_test() {
  // Without stabilization the checkerboard in u is a zero-energy mode of the correspondence model ...
  auto bare = checkerboard<Dim>(0.0, 1e9, false);
  auto stab = checkerboard<Dim>(0.5, 1e9, false);
  EXPECT_LT(bare.max_interior_energy, 1e-12 * stab.max_interior_energy);
  // ... and the stabilization resists it at every interior point.
  EXPECT_GT(stab.min_restoring, 0.0);
  // Same for micro-rotations when mu_c = 0 (no Cosserat coupling to resist it).
  auto bare_r = checkerboard<Dim>(0.0, 0.0, true);
  auto stab_r = checkerboard<Dim>(0.5, 0.0, true);
  EXPECT_LT(bare_r.max_interior_energy, 1e-12 * stab_r.max_interior_energy);
  EXPECT_GT(stab_r.min_restoring, 0.0);
}

TEST(V3ZeroEnergyModes, CheckerboardsAreResisted2D) { checkerboard_test<2>(); }
TEST(V3ZeroEnergyModes, CheckerboardsAreResisted3D) { checkerboard_test<3>(); }

TEST(ShapeTensor, PointsWithCollinearFamiliesCarryNoCorrespondenceStress) {
  // A one-point-wide strip: every family is collinear, so K is singular.
  test::Block b;
  b.nx = 10;
  b.ny = 1;
  Simulation<2> sim(test::block_case(b));
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    EXPECT_EQ(sim.state().shape_ok[i], 0);
    sim.state().displacement[i][0] = 1e-4 * sim.cloud().position[i][0];
  }
  sim.refresh(true);
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    EXPECT_TRUE(std::isfinite(sim.state().force[i].norm()));
    EXPECT_EQ(sim.state().stress[i].norm(), 0.0);
  }
  // The bond springs of the stabilization still hold the strip together: the ends are pulled in.
  EXPECT_GT(sim.state().force[0][0], 0.0);
  // A two-dimensional block is well conditioned everywhere, corners included.
  test::Block full;
  Simulation<2> block_sim(test::block_case(full));
  for (Index i = 0; i < block_sim.cloud().size(); ++i) EXPECT_EQ(block_sim.state().shape_ok[i], 1);
}

TEST(InitialStress, UniformInitialStressIsCarriedAndBalancedInside) {
  // sigma0 = -50 kPa (isotropic) with u = 0: every point carries it, interior points are in
  // equilibrium, and the free faces are pushed outward (a pre-compressed body wants to expand).
  test::Block b;
  b.nx = b.ny = 14;
  b.extra = "initial:\n  - effective_stress: -5.0e4\n";
  Simulation<2> sim(test::block_case(b));
  const auto& s = sim.state();
  const double scale = 5.0e4 * sim.cloud().volume[0] / sim.spec().spacing;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    EXPECT_LT((s.stress[i] + 5.0e4 * Mat<2>::Identity()).norm(), 1e-9);
    EXPECT_LT(std::abs(s.energy_density[i]), 1e-20);  // sigma0 : eps = 0 at zero strain
    if (test::interior(sim, i, 2.0)) {
      EXPECT_LT(s.force[i].norm(), 1e-10 * scale);
    }
  }
  const Index right = test::nearest_point(sim, Vec<2>(0.07, 0.035));  // on the right face
  const Index left = test::nearest_point(sim, Vec<2>(0.0, 0.035));
  EXPECT_GT(s.force[right][0], 0.0);
  EXPECT_LT(s.force[left][0], 0.0);
  // A 2-D isotropic value also sets the plane-strain sigma_zz.
  EXPECT_DOUBLE_EQ(s.initial_stress_zz[0], -5.0e4);
}

namespace {

// A block with a pre-crack (families cut beside it) and, with `symmetry`, a symmetry face.
template <int Dim>
test::Block precracked_block(int side, bool symmetry) {
  test::Block b;
  b.dim = Dim;
  b.nx = b.ny = b.nz = side;
  b.extra = Dim == 2 ? "fracture:\n  energy_release_rate: 100\n  precracks:\n    - {from: [-0.01, 0.04], to: [0.05, 0.04]}\n"
                     : "fracture:\n  energy_release_rate: 100\n  precracks:\n"
                       "    - {origin: [-0.01, 0.02, -0.01], edge_a: [0.035, 0, 0], edge_b: [0, 0, 0.065]}\n";
  if (symmetry) b.extra += "boundaries:\n  - {face: left, symmetry: true}\n";
  return b;
}

// Smooth, non-affine displacements, rotations and their rates.
template <int Dim>
void set_smooth_fields(Simulation<Dim>& sim) {
  auto& s = sim.state();
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    const Vec<Dim>& x = sim.cloud().position[i];
    for (int a = 0; a < Dim; ++a) {
      s.displacement[i][a] = 1e-5 * std::sin(90.0 * x[a] + 40.0 * x[(a + 1) % Dim] + a);
      s.velocity[i][a] = 1e-2 * std::cos(60.0 * x[a] - 30.0 * x[(a + 1) % Dim] + a);
    }
    for (int k = 0; k < DimTraits<Dim>::rot; ++k) {
      s.micro_rotation[i][k] = 2e-4 * std::cos(70.0 * x[0] - 50.0 * x[1] + k);
      s.angular_velocity[i][k] = 0.3 * std::sin(20.0 * x[0] + 80.0 * x[1] + k);
    }
  }
}

// The force pass's two ways of summing the bonds (ForceSums, formulation.md §5) on a deformed
// block with a pre-crack (families cut, so the first moments are far from zero beside it) and a
// symmetry face (mirrored points with reflected factors): the same forces and moments.
template <int Dim>
void split_sums_test() {
  Simulation<Dim> sim(test::block_case(precracked_block<Dim>(Dim == 2 ? 16 : 9, true)));
  auto& s = sim.state();
  set_smooth_fields(sim);
  sim.refresh(false);
  const auto mesh = sim.mesh();
  const BondWorkStep<Dim>* no_work = nullptr;
  compute_internal_forces(mesh, sim.stabilization(), s, true, no_work, ForceSums::per_bond);
  const auto force = s.force;
  const auto moment = s.moment;
  const auto energy = s.energy_density;
  compute_internal_forces(mesh, sim.stabilization(), s, true, no_work, ForceSums::split);
  double largest_force = 0.0, largest_moment = 0.0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    largest_force = std::max(largest_force, force[i].norm());
    largest_moment = std::max(largest_moment, moment[i].norm());
  }
  int cut = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    cut += s.first_moment[i].norm() > 0.1 * sim.cloud().volume[i] * sim.spec().spacing ? 1 : 0;
    EXPECT_LT((s.force[i] - force[i]).norm(), 1e-12 * largest_force) << i;
    EXPECT_LT((s.moment[i] - moment[i]).norm(), 1e-12 * largest_moment) << i;
    EXPECT_EQ(s.energy_density[i], energy[i]) << i;
  }
  EXPECT_GT(cut, 20);  // the i halves matter: many families are one-sided
  std::vector<double> work(mesh.family.neighbor.size(), 0.0);
  const BondWorkStep<Dim> work_step{s.velocity, s.angular_velocity, 1e-6, work};
  EXPECT_THROW(compute_internal_forces(mesh, sim.stabilization(), s, false, &work_step, ForceSums::split), std::logic_error);
}

// The deformation sums of point i bond by bond, as one point at a time makes them: the oracle of
// the lane loop (kernels/point_lanes.hpp, four points side by side), which must give the same bits.
template <int Dim>
void plain_deformation_sums(const SolidMesh<Dim>& mesh, const SolidState<Dim>& s, Index i, Mat<Dim>& sum_u, RotMat<Dim>& sum_w) {
  const auto& X = mesh.cloud.position;
  sum_u.setZero();
  sum_w.setZero();
  for (Index b = mesh.family.begin(i); b < mesh.family.end(i); ++b) {
    if (!mesh.bonds.intact[b]) continue;
    const Index j = mesh.family.neighbor[b];
    const Vec<Dim> xi = X[j] - X[i];
    const double wv = mesh.family.influence(b) * mesh.cloud.volume[j];
    const Rot<Dim> mean_rot = 0.5 * (s.micro_rotation[i] + s.micro_rotation[j]);
    const Vec<Dim> u_scaled = wv * ((s.displacement[j] - s.displacement[i]) - cross(mean_rot, xi));
    const Rot<Dim> w_scaled = wv * (s.micro_rotation[j] - s.micro_rotation[i]);
    for (int c = 0; c < Dim; ++c) {
      sum_u.col(c) += Vec<Dim>(u_scaled * xi[c]);
      sum_w.col(c) += Rot<Dim>(w_scaled * xi[c]);
    }
  }
}

// Point i's force (29), (8) and moment (30), (11) and the bond work (44) bond by bond.
template <int Dim>
void plain_forces(const SolidMesh<Dim>& mesh, const Stabilization& stab, const SolidState<Dim>& s, const BondWorkStep<Dim>& step,
                  Index i, Vec<Dim>& force, Rot<Dim>& moment, std::vector<double>& work) {
  const auto& X = mesh.cloud.position;
  force.setZero();
  moment.setZero();
  const double g_i = stab.factor(s.shape_ok[i]);
  for (Index b = mesh.family.begin(i); b < mesh.family.end(i); ++b) {
    if (!mesh.bonds.intact[b]) continue;
    const Index j = mesh.family.neighbor[b];
    const double w = mesh.family.influence(b), inv_len = mesh.family.inverse_length[b], g_j = stab.factor(s.shape_ok[j]);
    const Vec<Dim> xi = X[j] - X[i];
    const Vec<Dim> composite =
        (s.displacement[j] - s.displacement[i]) - cross(Rot<Dim>(0.5 * (s.micro_rotation[i] + s.micro_rotation[j])), xi);
    const Rot<Dim> rel_rot = s.micro_rotation[j] - s.micro_rotation[i];
    const Vec<Dim> t_net =
        w * ((s.stress_shape[i] + s.stress_shape[j]) * xi) +
        (0.5 * stab.c_u * w * inv_len) * (g_i * (composite - s.strain[i] * xi) + g_j * (composite - s.strain[j] * xi));
    const Rot<Dim> m_net =
        w * ((s.couple_shape[i] + s.couple_shape[j]) * xi) +
        (0.5 * stab.c_theta * w * inv_len) * (g_i * (rel_rot - s.wryness[i] * xi) + g_j * (rel_rot - s.wryness[j] * xi));
    force += mesh.cloud.volume[j] * t_net;
    moment += mesh.cloud.volume[j] * (m_net + 0.5 * cross(xi, t_net));
    if (composite.dot(xi) <= 0.0) continue;
    const auto& vh = step.half_velocity;
    const auto& wh = step.half_angular_velocity;
    const Vec<Dim> d_composite = step.dt * ((vh[j] - vh[i]) - cross(Rot<Dim>(0.5 * (wh[i] + wh[j])), xi));
    work[b] += t_net.dot(d_composite) + m_net.dot(Rot<Dim>(step.dt * (wh[j] - wh[i])));
  }
  force *= mesh.cloud.volume[i];
  moment *= mesh.cloud.volume[i];
}

// The lane loops against the plain sums on the deformed, pre-cracked block of split_sums_test
// (families of every size, broken bonds, a point count that is no multiple of four, so the last
// group has empty lanes): every point gets its own bonds, none of another lane's.
template <int Dim>
void lanes_test() {
  Simulation<Dim> sim(test::block_case(precracked_block<Dim>(Dim == 2 ? 15 : 9, false)));
  auto& s = sim.state();
  const Index n = sim.cloud().size();
  ASSERT_NE(n % 4, 0);
  set_smooth_fields(sim);
  sim.refresh(false);  // the lanes' deformation, stresses and forces
  const auto mesh = sim.mesh();
  int broken = 0;
  for (std::size_t bond = 0; bond < mesh.bonds.intact.size(); ++bond) broken += mesh.bonds.intact[bond] ? 0 : 1;
  EXPECT_GT(broken, 20);
  for (Index i = 0; i < n; ++i) {
    Mat<Dim> sum_u;
    RotMat<Dim> sum_w;
    plain_deformation_sums(mesh, s, i, sum_u, sum_w);
    const bool ok = s.shape_ok[i];
    EXPECT_EQ(s.strain[i], ok ? Mat<Dim>(sum_u * s.shape_inv[i]) : Mat<Dim>::Zero()) << i;
    EXPECT_EQ(s.wryness[i], ok ? RotMat<Dim>(sum_w * s.shape_inv[i]) : RotMat<Dim>::Zero()) << i;
  }
  std::vector<double> work(mesh.family.bonds(), 0.0), plain_work = work;
  const BondWorkStep<Dim> step{s.velocity, s.angular_velocity, 1e-6, work};
  compute_internal_forces(mesh, sim.stabilization(), s, false, &step, ForceSums::per_bond);
  double largest_force = 0.0, largest_moment = 0.0, largest_work = 0.0;
  Array<Vec<Dim>> force(n);
  Array<Rot<Dim>> moment(n);
  for (Index i = 0; i < n; ++i) {
    plain_forces(mesh, sim.stabilization(), s, step, i, force[i], moment[i], plain_work);
    largest_force = std::max(largest_force, force[i].norm());
    largest_moment = std::max(largest_moment, moment[i].norm());
  }
  int working = 0;
  for (std::size_t bond = 0; bond < work.size(); ++bond) {
    largest_work = std::max(largest_work, std::abs(plain_work[bond]));
    working += plain_work[bond] != 0.0 ? 1 : 0;
  }
  EXPECT_GT(working, static_cast<int>(work.size() / 4));
  for (Index i = 0; i < n; ++i) {
    EXPECT_LT((s.force[i] - force[i]).norm(), 1e-12 * largest_force) << i;
    EXPECT_LT((s.moment[i] - moment[i]).norm(), 1e-12 * largest_moment) << i;
  }
  for (std::size_t bond = 0; bond < work.size(); ++bond) {
    EXPECT_LT(std::abs(work[bond] - plain_work[bond]), 1e-12 * largest_work) << bond;
    EXPECT_EQ(work[bond] != 0.0, plain_work[bond] != 0.0) << bond;
  }
}

}  // namespace

// A pass over a list of points (Skeleton's: the mirrors left out) on the block of split_sums_test,
// with a list that shifts every group of four: each listed point gets the bits the pass over
// every point gives it, with and without the bond work and the energy; the points left out keep
// their deformation and have zero force, moment and energy.
template <int Dim>
void listed_points_test() {
  Simulation<Dim> sim(test::block_case(precracked_block<Dim>(Dim == 2 ? 15 : 9, true)));
  auto& s = sim.state();
  const Index n = sim.cloud().size();
  set_smooth_fields(sim);
  sim.refresh(false);
  const auto mesh = sim.mesh();
  std::vector<Index> listed;
  for (Index i = 0; i < n; ++i)
    if ((i * 7919) % 5 != 0) listed.push_back(i);
  if (listed.size() % 4 == 0) listed.pop_back();  // the last group has empty lanes
  compute_deformation(mesh, sim.stabilization(), s);
  const auto strain = s.strain;
  const auto wryness = s.wryness;
  for (auto& e : s.strain) e.setConstant(7.0);
  compute_deformation(mesh, sim.stabilization(), s, &listed);
  std::vector<unsigned char> in_list(n, 0);
  for (Index i : listed) in_list[i] = 1;
  for (Index i = 0; i < n; ++i) {
    EXPECT_EQ(s.strain[i], in_list[i] ? strain[i] : Mat<Dim>::Constant(7.0)) << i;
    if (in_list[i]) {
      EXPECT_EQ(s.wryness[i], wryness[i]) << i;
    }
  }
  s.strain = strain;
  compute_stresses(sim.model(), s);
  for (const bool with_work : {false, true}) {
    std::vector<double> work(mesh.family.bonds(), 0.0), listed_work = work;
    const BondWorkStep<Dim> step{s.velocity, s.angular_velocity, 1e-6, work},
        listed_step{s.velocity, s.angular_velocity, 1e-6, listed_work};
    compute_internal_forces(mesh, sim.stabilization(), s, true, with_work ? &step : nullptr);
    const auto force = s.force;
    const auto moment = s.moment;
    const auto energy = s.energy_density;
    compute_internal_forces(mesh, sim.stabilization(), s, true, with_work ? &listed_step : nullptr, ForceSums::per_bond, &listed);
    for (Index i = 0; i < n; ++i) {
      EXPECT_EQ(s.force[i], in_list[i] ? force[i] : Vec<Dim>::Zero()) << i;
      EXPECT_EQ(s.moment[i], in_list[i] ? moment[i] : Rot<Dim>::Zero()) << i;
      EXPECT_EQ(s.energy_density[i], in_list[i] ? energy[i] : 0.0) << i;
      for (Index b = mesh.family.begin(i); with_work && b < mesh.family.end(i); ++b)
        EXPECT_EQ(listed_work[b], in_list[i] ? work[b] : 0.0) << i;
    }
  }
}

TEST(Lanes, EachPointSumsItsOwnBonds2D) { lanes_test<2>(); }
TEST(Lanes, EachPointSumsItsOwnBonds3D) { lanes_test<3>(); }
TEST(Lanes, AListedPointGetsTheWholePassesBits2D) { listed_points_test<2>(); }
TEST(Lanes, AListedPointGetsTheWholePassesBits3D) { listed_points_test<3>(); }
TEST(ForceSums, SplitSumsGiveThePerBondForces2D) { split_sums_test<2>(); }
TEST(ForceSums, SplitSumsGiveThePerBondForces3D) { split_sums_test<3>(); }
