// The pore water (formulation.md §2-§5): V1 for the pressure (a linear pressure has an exact
// gradient and no net flow), V3 for the pressure (a checkerboard is invisible to the nonlocal
// gradient and decays only through the flow stabilization), the fluid's stable step against the
// flow operator's spectrum, V9 (undrained storage, unsaturated and saturated), the pore forces
// with the initial effective stress, and V10 (cubic-law flux of a uniform-aperture fracture band).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "muppm/kernels/fluid_kernels.hpp"
#include "muppm/loads/symmetry.hpp"
#include "muppm/solvers/implicit_bulk.hpp"
#include "support/fields.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

const char* saturated_fluid =
    "fluid:\n  water: {density: 1000, viscosity: 1.0e-3, bulk_modulus: 2.2e9}\n"
    "  permeability: 1.0e-12\n  retention: {model: saturated}\n";

const char* unsaturated_fluid =
    "fluid:\n  water: {density: 1000, viscosity: 1.0e-3, bulk_modulus: 2.2e9}\n"
    "  hydraulic_conductivity: 1.0e-20\n  retention: {air_entry_pressure: 5.0e5, n: 1.8}\n";

test::Block fluid_block(const std::string& fluid, int n = 12, double G = 0.5) {
  test::Block b;
  b.nx = b.ny = n;
  b.extra = fluid + "  stabilization: " + std::to_string(G) + "\n";
  return b;
}

// The fluid pieces of a case, driven by hand.
struct FluidRig {
  Simulation<2> sim;
  PoreFluid<2> fluid;
  FluidContext<2> ctx;
  FlowStabilization stab;

  explicit FluidRig(const test::Block& b)
      : sim(test::block_case(b)),
        fluid(pore_water_setup(sim.spec()), sim.mesh()),
        ctx{Vec<2>::Zero(), sim.spec().spacing, sim.spec().material.porosity},
        stab(flow_stabilization(2, sim.spec().fluid.stabilization, sim.spec().horizon, 1.0)) {
    fluid.start(sim.mesh(), sim.state());
  }
  // The bulk rate dp/dt at the pressures now, the skeleton at rest.
  const std::vector<double>& rates() {
    auto& f = fluid.state();
    update_fluid_constitutive(sim.spec().fluid, ctx, sim.state().crack_width, f);
    compute_potential_gradient(sim.mesh(), ctx, f);
    compute_bulk_rates(sim.mesh(), stab, ctx, f);
    return f.rate;
  }
};

}  // namespace

// The potential gradient's lane loop (four points side by side) against one point at a time, bond
// by bond, with the water's weight and a rough pressure on a grid whose point count is no multiple
// of four: the same bits at every point (a lane that read another point's bonds fails it).
TEST(PorePressure, GradientLanesGiveEachPointsOwnSumBitForBit) {
  FluidRig rig(fluid_block(saturated_fluid, 13));
  auto& f = rig.fluid.state();
  const auto mesh = rig.sim.mesh();
  const auto& X = mesh.cloud.position;
  const auto& fam = mesh.family;
  const Index n = mesh.cloud.size();
  ASSERT_NE(n % 4, 0);
  rig.ctx.water_weight = Vec<2>(0.0, -9810.0);
  for (Index i = 0; i < n; ++i) f.pressure[i] = 1e5 * std::sin(40.0 * X[i][0]) + 3e4 * ((i * 7919) % 11);
  compute_potential_gradient(mesh, rig.ctx, f);
  for (Index i = 0; i < n; ++i) {
    Vec<2> sum = Vec<2>::Zero();
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      const Vec<2> xi = X[j] - X[i];
      const double dphi = (f.pressure[j] - f.pressure[i]) - (rig.ctx.water_weight[0] * xi[0] + rig.ctx.water_weight[1] * xi[1]);
      sum += (fam.influence(b) * mesh.cloud.volume[j] * dphi) * xi;
    }
    EXPECT_EQ(f.gradient[i], Vec<2>(f.shape_inv[i] * sum)) << i;
  }
}

// The gradient and pore-force passes over a list of points (the layers left out) with a list that
// shifts every group of four, beside a pressurised pre-crack: each listed point gets the bits the
// pass over every point gives it; the others keep their gradient and have zero pore force.
TEST(PorePressure, AListedPointGetsTheWholePassesBits) {
  test::Block block = fluid_block(saturated_fluid, 13);
  block.extra += "fracture:\n  energy_release_rate: 100\n  precracks:\n    - {from: [-0.01, 0.03], to: [0.05, 0.03]}\n";
  FluidRig rig(block);
  auto& f = rig.fluid.state();
  auto& s = rig.sim.state();
  const auto mesh = rig.sim.mesh();
  const auto& X = mesh.cloud.position;
  const Index n = mesh.cloud.size();
  int fractured = 0;
  for (Index i = 0; i < n; ++i) {
    f.pressure[i] = 1e5 * std::sin(40.0 * X[i][0]) + 3e4 * ((i * 7919) % 11);
    if (f.has_fracture[i]) f.fracture_pressure[i] = 2e5 * (1.0 + 5.0 * X[i][0]), ++fractured;
  }
  ASSERT_GT(fractured, 4);
  std::vector<Index> listed;
  std::vector<unsigned char> in_list(n, 0);
  for (Index i = 0; i < n; ++i)
    if ((i * 7919) % 5 != 0) listed.push_back(i), in_list[i] = 1;
  ASSERT_NE(listed.size() % 4, 0u);
  rig.ctx.water_weight = Vec<2>(0.0, -9810.0);
  compute_potential_gradient(mesh, rig.ctx, f);
  const auto gradient = f.gradient;
  for (auto& g : f.gradient) g.setConstant(7.0);
  compute_potential_gradient(mesh, rig.ctx, f, nullptr, &listed);
  for (Index i = 0; i < n; ++i) EXPECT_EQ(f.gradient[i], in_list[i] ? gradient[i] : Vec<2>::Constant(7.0)) << i;
  rig.fluid.pore_forces(mesh, s);
  const auto force = s.pore_force;
  const auto moment = s.pore_moment;
  rig.fluid.pore_forces(mesh, s, &listed);
  for (Index i = 0; i < n; ++i) {
    EXPECT_EQ(s.pore_force[i], in_list[i] ? force[i] : Vec<2>::Zero()) << i;
    EXPECT_EQ(s.pore_moment[i], in_list[i] ? moment[i] : Rot<2>::Zero()) << i;
  }
}

TEST(PorePressure, LinearPressureHasExactGradientAndNoNetFlow) {
  FluidRig rig(fluid_block(saturated_fluid));
  auto& f = rig.fluid.state();
  const auto& X = rig.sim.cloud().position;
  for (Index i = 0; i < rig.sim.cloud().size(); ++i) f.pressure[i] = 1e5 + 3e6 * X[i][0] - 2e6 * X[i][1];
  const auto& rate = rig.rates();
  double scale = 0.0;
  for (Index i = 0; i < rig.sim.cloud().size(); ++i) {
    EXPECT_NEAR(f.gradient[i][0], 3e6, 1e-10 * 3e6) << i;  // (20), every point
    EXPECT_NEAR(f.gradient[i][1], -2e6, 1e-10 * 3e6) << i;
    scale = std::max(scale, std::abs(rate[i]));
  }
  ASSERT_GT(scale, 0.0);  // the faces do see net flow (no layer there)
  for (Index i = 0; i < rig.sim.cloud().size(); ++i)
    if (test::interior(rig.sim, i, 2.0)) {
      EXPECT_LT(std::abs(rate[i]), 1e-10 * scale) << i;
    }
}

TEST(PorePressure, CheckerboardDecaysOnlyThroughTheStabilization) {
  double decay[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    FluidRig rig(fluid_block(saturated_fluid, 16, k == 0 ? 0.0 : 0.5));
    auto& f = rig.fluid.state();
    const double dx = rig.sim.spec().spacing;
    for (Index i = 0; i < rig.sim.cloud().size(); ++i) {
      const auto& x = rig.sim.cloud().position[i];
      const long parity = std::lround(x[0] / dx - 0.5) + std::lround(x[1] / dx - 0.5);
      f.pressure[i] = parity % 2 == 0 ? 1e3 : -1e3;
    }
    const auto& rate = rig.rates();
    double worst = -1e300, sum = 0.0;
    for (Index i = 0; i < rig.sim.cloud().size(); ++i) {
      if (!test::interior(rig.sim, i, 2.0)) continue;
      worst = std::max(worst, rate[i] * f.pressure[i]);
      sum += std::abs(rate[i]);
    }
    decay[k] = sum;
    if (k == 1) {
      EXPECT_LT(worst, 0.0) << "every interior point must move back toward the mean";
    }
  }
  EXPECT_LT(decay[0], 1e-9 * decay[1]) << "the nonlocal gradient sees no checkerboard";
  EXPECT_GT(decay[1], 0.0);
}

TEST(PorePressure, StableStepBoundsTheFlowOperator) {
  FluidRig rig(fluid_block(saturated_fluid, 8));
  auto& f = rig.fluid.state();
  const Index n = rig.sim.cloud().size();
  Eigen::MatrixXd A(n, n);
  for (Index k = 0; k < n; ++k) {
    std::fill(f.pressure.begin(), f.pressure.end(), 0.0);
    f.pressure[k] = 1.0;
    const auto& rate = rig.rates();
    for (Index i = 0; i < n; ++i) A(i, k) = rate[i];
  }
  Eigen::EigenSolver<Eigen::MatrixXd> eig(A, false);
  double largest = 0.0, growth = 0.0;
  for (Index i = 0; i < n; ++i) {
    largest = std::max(largest, std::abs(eig.eigenvalues()[i]));
    growth = std::max(growth, eig.eigenvalues()[i].real());
  }
  EXPECT_LT(growth, 1e-9 * largest) << "the flow operator must not amplify";
  std::fill(f.pressure.begin(), f.pressure.end(), 0.0);
  rig.rates();
  const double bound = rig.fluid.stable_steps(rig.sim.mesh()).bulk;
  const double exact = 2.0 / largest;  // forward Euler on real negative eigenvalues
  EXPECT_LE(bound, exact) << "bound " << bound << " true limit " << exact;
  EXPECT_GT(bound, 0.3 * exact) << "bound " << bound << " true limit " << exact;
  RecordProperty("fluid_step_bound_over_limit", std::to_string(bound / exact));
}

namespace {

// V9: compress the block affinely (every point the same volume change), so no water moves, in
// `steps` steps of the fluid; returns the pressure of a point and its initial value.
std::pair<double, double> undrained(const std::string& fluid, double p0, double volumetric, int steps) {
  test::Block b = fluid_block(fluid, 10);
  b.extra += "initial:\n  - {pressure: " + std::to_string(p0) + "}\n";
  FluidRig rig(b);
  auto& s = rig.sim.state();
  const Vec<2> center = test::box_center(rig.sim);
  for (int k = 1; k <= steps; ++k) {
    const double eps = 0.5 * volumetric * k / steps;  // 2-D: tr = 2 eps
    for (Index i = 0; i < rig.sim.cloud().size(); ++i) s.displacement[i] = eps * (rig.sim.cloud().position[i] - center);
    rig.sim.refresh(false);
    rig.fluid.advance(0.0, 1e-6, rig.sim.mesh(), s);
  }
  const Index probe = test::nearest_point(rig.sim, center);
  return {rig.fluid.state().pressure[probe], p0};
}

}  // namespace

TEST(PorePressure, V9UndrainedCompressionOfAnUnsaturatedBlock) {
  const RetentionSpec r{RetentionSpec::Model::van_genuchten, 5e5, 1.8, 1.0 - 1.0 / 1.8};
  const WaterSpec w;
  const double phi = 0.2, p0 = -5e4, dv = -2e-4;
  // The exact undrained path dp/d(eps_v) = -S(p) / C(p), by a fine Runge-Kutta integration.
  auto slope = [&](double p) { return -r.saturation(p) / storage_coefficient(phi, r, w, p); };
  double p = p0;
  const int fine = 20000;
  for (int k = 0; k < fine; ++k) {
    const double h = dv / fine;
    const double k1 = slope(p), k2 = slope(p + 0.5 * h * k1), k3 = slope(p + 0.5 * h * k2), k4 = slope(p + h * k3);
    p += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const auto [got, start] = undrained(unsaturated_fluid, p0, dv, 400);
  EXPECT_NEAR(got - start, p - p0, 0.01 * std::abs(p - p0));
  RecordProperty("unsaturated_dp_over_exact", std::to_string((got - start) / (p - p0)));
  // A small compression: dp = -S_r d(eps_v) / C at p0.
  const double small = -1e-6;
  const auto [got_small, start_small] = undrained(unsaturated_fluid, p0, small, 20);
  const double linear = -r.saturation(p0) * small / storage_coefficient(phi, r, w, p0);
  EXPECT_NEAR(got_small - start_small, linear, 0.01 * std::abs(linear));
}

TEST(Retention, EveryShortcutAgreesWithTheFullStateAndItsDerivative) {
  // The kernels take S_r alone (two pow calls), S_r with dS_r/dp (storage) or all three with k_r:
  // the same S_r and slope bit for bit, the slope the derivative of S_r, k_r Mualem's (27) of S_r;
  // for van Genuchten (10) and for a saturated crack that cavitates (27c).
  RetentionSpec vg{RetentionSpec::Model::van_genuchten, 5e5, 1.8, 1.0 - 1.0 / 1.8};
  RetentionSpec cav{RetentionSpec::Model::saturated};
  cav.cavitation_pressure = -1e5;
  for (const RetentionSpec& r : {vg, cav}) {
    for (double p : {1e5, 0.0, -1.0, -3e3, -5e4, -2e5, -5e5, -3e6, -4e7}) {
      const RetentionSpec::State full = r.state(p), storage = r.state(p, false);
      EXPECT_EQ(r.saturation(p), full.saturation) << r.model_name() << " p " << p;
      EXPECT_EQ(storage.saturation, full.saturation) << p;
      EXPECT_EQ(storage.slope, full.slope) << p;
      // Where 1 - S_r < 1e-6 both the difference quotient and Mualem's 1 - (1 - S^(1/m))^m lose
      // their digits to cancellation (the kernels' form x^n / b keeps them): not compared there.
      if (1.0 - full.saturation < 1e-6) continue;
      const double dp = 1e-6 * std::abs(p);
      const double slope = (r.saturation(p + dp) - r.saturation(p - dp)) / (2.0 * dp);
      EXPECT_NEAR(full.slope, slope, 1e-6 * std::abs(slope)) << r.model_name() << " p " << p;
      if (r.saturated()) continue;  // the cavitated crack's k_r is its S_r
      EXPECT_NEAR(full.relative_permeability, r.relative_permeability(full.saturation), 1e-12) << p;
    }
  }
}

TEST(PorePressure, V9UndrainedCompressionSaturated) {
  const double dv = -1e-5;
  const auto [got, start] = undrained(unsaturated_fluid, 0.0, dv, 10);
  const double expected = -dv * 2.2e9 / 0.2;  // S = 1, C = phi / K_w
  EXPECT_NEAR(got - start, expected, 0.01 * expected);
}

TEST(PoreForces, ZeroTotalStressBalancesTheInitialSuction) {
  for (bool balanced : {true, false}) {
    test::Block b = fluid_block(unsaturated_fluid, 14);
    b.extra += std::string("initial:\n  - {pressure: -5.0e4") + (balanced ? ", effective_stress: zero_total_stress" : "") + "}\n";
    Simulation<2> sim(test::block_case(b));
    const auto& s = sim.state();
    const double face_force = 5e4 * sim.spec().spacing;  // order of a face point's push (per unit thickness)
    Vec<2> net = Vec<2>::Zero();
    for (Index i = 0; i < sim.cloud().size(); ++i) {
      const Vec<2> total = s.force[i] + s.pore_force[i];
      net += s.pore_force[i];
      if (balanced) {
        EXPECT_LT(total.norm(), 1e-9 * face_force) << i;
      } else if (test::interior(sim, i, 2.0)) {  // neighbours with full families too
        EXPECT_LT(s.pore_force[i].norm(), 1e-9 * face_force) << i;
      }
    }
    EXPECT_LT(net.norm(), 1e-9 * face_force);
    if (!balanced) {  // suction pulls the free faces in
      const Index top = test::nearest_point(sim, Vec<2>(0.035, 0.0699));
      EXPECT_LT(s.pore_force[top][1], -1e-3 * face_force);
    }
  }
}

// The pore forces and moments are the work conjugates of the volume change that drives the
// pressure: f_i = dPhi/du_i, c_i = dPhi/dtheta_i with Phi = sum_k V_k (S p)_k tr eps_k (the
// water's part -S p 1 of the total stress does the work -Phi), also
// next to a crack, where the strain sees only intact bonds. (Pore forces over all bonds with
// K^p, the first version, broke this at the crack and fed energy into the fragments of
// Examples 3-4.) Central differences are exact here: eps is linear in u and theta.
TEST(PoreForces, AreTheWorkConjugatesOfTheVolumeChangeNextToACrack) {
  test::Block b = fluid_block(unsaturated_fluid, 14);
  b.extra += "fracture:\n  energy_release_rate: 1.0e6\n  precracks:\n    - {from: [-0.01, 0.035], to: [0.04, 0.035]}\n";
  Simulation<2> sim(test::block_case(b));
  PoreFluid<2> fluid(pore_water_setup(sim.spec()), sim.mesh());
  fluid.start(sim.mesh(), sim.state());
  auto& f = fluid.state();
  auto& s = sim.state();
  const auto mesh = sim.mesh();
  for (Index i = 0; i < sim.cloud().size(); ++i) {  // a smooth, non-uniform S p; no crack water
    const auto& x = sim.cloud().position[i];
    f.pressure[i] = -5e4 * (1.0 + 3.0 * x[0] + 7.0 * x[1] * x[1] / 0.07);
    f.saturation[i] = 0.9 + 0.5 * x[0];
    if (f.has_fracture[i]) f.fracture_pressure[i] = 0.0;
  }
  long cut = 0;
  for (unsigned char intact : mesh.bonds.intact) cut += intact ? 0 : 1;
  ASSERT_GT(cut, 0);
  auto potential = [&] {
    compute_deformation(mesh, sim.stabilization(), s);
    double phi = 0.0;
    for (Index k = 0; k < sim.cloud().size(); ++k)
      if (s.shape_ok[k]) phi += sim.cloud().volume[k] * f.saturation[k] * f.pressure[k] * s.strain[k].trace();
    return phi;
  };
  potential();
  fluid.pore_forces(mesh, s);
  const double h = 1e-7, scale = 5e4 * sim.spec().spacing;
  int checked = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    const auto& x = sim.cloud().position[i];
    if (std::abs(x[1] - 0.035) > 2.0 * sim.spec().horizon || x[0] > 0.06) continue;  // beside the crack
    for (int a = 0; a < 3; ++a) {
      double& dof = a < 2 ? s.displacement[i][a] : s.micro_rotation[i][0];
      dof += h;
      const double plus = potential();
      dof -= 2.0 * h;
      const double minus = potential();
      dof += h;
      const double derivative = (plus - minus) / (2.0 * h);
      const double pore = a < 2 ? s.pore_force[i][a] : s.pore_moment[i][0];
      EXPECT_NEAR(pore, derivative, 1e-6 * scale) << "point " << i << " component " << a;
      ++checked;
    }
  }
  EXPECT_GT(checked, 60);
}

// A uniform fracture pressure pushes each face of a crack with the traction p_f: the pore forces
// on the points above a crack through the whole block sum to p_f L h (L the crack's length in the
// body, h the thickness; exactly, as the continuum integral behind (9)) and the body's net force
// is zero. Every broken bond across the crack carries p_f, also from the rows that are not
// fractured themselves (their bonds across it broke too); over the bonds between the two
// fractured rows alone the push was 15 % of p_f L h at delta = 3 dx.
TEST(PoreForces, CrackPressurePushesTheFacesWithItsTraction) {
  for (double factor : {3.0, 4.0}) {
    test::Block b = fluid_block(saturated_fluid, 24);
    b.factor = factor;
    b.extra += "fracture:\n  energy_release_rate: 1.0e6\n  precracks:\n    - {from: [-0.01, 0.06], to: [0.13, 0.06]}\n";
    Simulation<2> sim(test::block_case(b));
    PoreFluid<2> fluid(pore_water_setup(sim.spec()), sim.mesh());
    fluid.start(sim.mesh(), sim.state());
    auto& f = fluid.state();
    auto& s = sim.state();
    const double pf = 1e5;
    for (Index i = 0; i < sim.cloud().size(); ++i) {
      f.pressure[i] = 0.0;
      if (f.has_fracture[i]) f.fracture_pressure[i] = pf;
    }
    fluid.pore_forces(sim.mesh(), s);
    Vec<2> up = Vec<2>::Zero(), net = Vec<2>::Zero();
    for (Index i = 0; i < sim.cloud().size(); ++i) {
      net += s.pore_force[i];
      if (sim.cloud().position[i][1] > 0.06) up += s.pore_force[i];
    }
    const double traction = pf * 0.12 * sim.cloud().thickness;  // the block is 0.12 m wide
    EXPECT_NEAR(up[1] / traction, 1.0, 1e-9) << "delta = " << factor << " dx";
    EXPECT_NEAR(up[0] / traction, 0.0, 1e-9);
    EXPECT_LT(net.norm(), 1e-9 * traction);
  }
}

namespace {

// The pore forces (8), (11) with (37) and (9) summed bond by bond, one point at a time: the
// oracle of the lane loop (kernels/point_lanes.hpp). The crack pressure a point sees: its own
// S_rf p_f, else the mean over its broken bonds to fractured points (compute_pore_forces).
template <int Dim>
void plain_pore_forces(const SolidMesh<Dim>& mesh, const FluidState<Dim>& f, const SolidState<Dim>& s, Array<Vec<Dim>>& force,
                       Array<Rot<Dim>>& moment) {
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index n = mesh.cloud.size();
  std::vector<double> crack(n, std::nan(""));
  Array<Mat<Dim>> load_shape(n, Mat<Dim>::Zero());
  bool bulk_loaded = false;
  for (Index i = 0; i < n; ++i) {
    if (s.shape_ok[i] && !f.dry[i]) {
      load_shape[i] = (std::isnan(f.face_load[i]) ? f.saturation[i] * f.pressure[i] : f.face_load[i]) * s.shape_inv[i];
      bulk_loaded = true;
    }
    if (f.has_fracture[i]) {
      crack[i] = f.fracture_saturation[i] * f.fracture_pressure[i];
      continue;
    }
    double weighted = 0.0, weight = 0.0;
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      if (!mesh.bonds.broken(b) || !f.has_fracture[j]) continue;
      weighted += V[j] * f.fracture_saturation[j] * f.fracture_pressure[j];
      weight += V[j];
    }
    if (weight > 0.0) crack[i] = weighted / weight;
  }
  for (Index i = 0; i < n; ++i) {
    Vec<Dim> sum = Vec<Dim>::Zero();
    Rot<Dim> couple = Rot<Dim>::Zero();
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      const Vec<Dim> xi = X[j] - X[i];
      Vec<Dim> p_net;
      if (mesh.bonds.intact[b] && bulk_loaded)
        p_net = (load_shape[i] + load_shape[j]) * xi;
      else if (mesh.bonds.broken(b) && !std::isnan(crack[i]) && !std::isnan(crack[j]))
        p_net = crack[i] * (f.shape_inv[i] * xi) + crack[j] * (f.shape_inv[j] * xi);
      else
        continue;
      sum += V[j] * p_net;
      couple += V[j] * (0.5 * cross(xi, p_net));
    }
    force[i] = -V[i] * sum;
    moment[i] = -V[i] * couple;
  }
}

// The lanes' pore forces against the plain sums beside a pre-crack with fracture pressures that
// vary along it and bulk pressures that vary over the body: intact bonds, bonds across the crack
// from fractured points and from the rows beside them, points with no term.
template <int Dim>
void pore_force_lanes_test() {
  test::Block b;
  b.dim = Dim;
  b.nx = b.ny = b.nz = Dim == 2 ? 23 : 9;
  b.extra = std::string(saturated_fluid) +
            (Dim == 2 ? "fracture:\n  energy_release_rate: 1.0e6\n  precracks:\n    - {from: [-0.01, 0.06], to: [0.08, 0.06]}\n"
                      : "fracture:\n  energy_release_rate: 1.0e6\n  precracks:\n"
                        "    - {origin: [-0.01, 0.02, -0.01], edge_a: [0.035, 0, 0], edge_b: [0, 0, 0.065]}\n");
  Simulation<Dim> sim(test::block_case(b));
  PoreFluid<Dim> fluid(pore_water_setup(sim.spec()), sim.mesh());
  fluid.start(sim.mesh(), sim.state());
  auto& f = fluid.state();
  auto& s = sim.state();
  const Index n = sim.cloud().size();
  int fractured = 0;
  for (Index i = 0; i < n; ++i) {
    const auto& x = sim.cloud().position[i];
    f.pressure[i] = 2e4 * std::sin(40.0 * x[0] + 25.0 * x[1]);
    if (!f.has_fracture[i]) continue;
    f.fracture_pressure[i] = 1e5 * (1.0 + 5.0 * x[0]);
    ++fractured;
  }
  ASSERT_GT(fractured, 10);
  fluid.pore_forces(sim.mesh(), s);
  Array<Vec<Dim>> force(n);
  Array<Rot<Dim>> moment(n);
  plain_pore_forces(sim.mesh(), f, s, force, moment);
  double largest_force = 0.0, largest_moment = 0.0;
  for (Index i = 0; i < n; ++i) {
    largest_force = std::max(largest_force, force[i].norm());
    largest_moment = std::max(largest_moment, moment[i].norm());
  }
  for (Index i = 0; i < n; ++i) {
    EXPECT_LT((s.pore_force[i] - force[i]).norm(), 1e-12 * largest_force) << i;
    EXPECT_LT((s.pore_moment[i] - moment[i]).norm(), 1e-12 * largest_moment) << i;
  }
}

}  // namespace

TEST(PoreForces, LanesGiveThePlainSums2D) { pore_force_lanes_test<2>(); }
TEST(PoreForces, LanesGiveThePlainSums3D) { pore_force_lanes_test<3>(); }

namespace {

double band_flux_ratio(const std::string& mode) {
  const double a = 1e-4, dp = 1e5, mu = 1e-3, length = 0.18;
  test::Block b;
  b.nx = 36;
  b.ny = 8;
  b.extra =
      "fluid:\n  water: {viscosity: 1.0e-3}\n  hydraulic_conductivity: 1.0e-20\n  retention: {model: saturated}\n"
      "  residual_aperture: 1.0e-4\n  fracture_flow: " +
      mode + "\n" +
      "fracture:\n  energy_release_rate: 1.0e6\n  precracks:\n    - {from: [-0.03, 0.02], to: [0.21, 0.02]}\n"
      "boundaries:\n  - {face: left, pressure: 1.0e5}\n  - {face: right, pressure: 0}\n";
  FluidRig rig(b);
  // The skeleton stays at rest (the crack width is 0, so the aperture is a_min = a everywhere).
  // Steady after a few L^2 / D (D = a^2 K_w / (12 mu) = 1.8e3 m^2/s): 1.8e-5 s.
  for (int k = 0; k < 10; ++k) rig.fluid.advance(k * 1e-5, 1e-5, rig.sim.mesh(), rig.sim.state());
  const auto& f = rig.fluid.state();
  const auto& cloud = rig.sim.cloud();
  double out_right = 0.0, in_left = 0.0;
  for (Index i = 0; i < cloud.size(); ++i) {
    if (!f.prescribed[i]) continue;
    const bool right = cloud.position[i][0] > length;
    (right ? out_right : in_left) += cloud.volume[i] * (f.boundary_inflow[i] + f.fracture_boundary_inflow[i]);
  }
  const double cubic_law = a * a * a * dp / (12.0 * mu * length);  // per unit thickness
  EXPECT_NEAR(-in_left, out_right, 0.01 * cubic_law) << mode << ": steady, what enters leaves";
  return out_right / cubic_law;
}

}  // namespace

TEST(FractureFlow, V10UniformApertureBandCarriesTheCubicLawFlux) {
  for (const char* mode : {"explicit", "implicit"}) {
    const double ratio = band_flux_ratio(mode);
    EXPECT_NEAR(ratio, 1.0, 0.05) << mode;
    RecordProperty(std::string("cubic_law_flux_ratio_") + mode, std::to_string(ratio));
  }
}

TEST(FractureFlow, BulkAndFractureExchangeConservesWater) {
  // A closed block (no pressure faces): a pre-crack whose fracture space starts at a deeper
  // suction than the bulk draws water from it (14); the sub-cycled exchange gives back to the
  // bulk what the fracture took (exactly in the linearised storage C dp the explicit update uses;
  // the water content S_r(p) is curved, so the measured balance carries the step's O(dp^2)).
  test::Block b;
  b.nx = 20;
  b.ny = 10;
  b.extra = std::string(unsaturated_fluid) + "  residual_aperture: 1.0e-4\n" +
            "fracture:\n  energy_release_rate: 1.0e6\n  precracks:\n    - {from: [0.02, 0.025], to: [0.08, 0.025]}\n"
            "initial:\n  - {pressure: -5.0e4, fracture_pressure: -3.0e5}\n";
  b.extra.replace(b.extra.find("1.0e-20"), 7, "1.0e-7");  // a permeable bulk, so the exchange is fast
  FluidRig rig(b);
  const double before = rig.fluid.water_volume(rig.sim.mesh());
  double fracture_before = 0.0, fracture_after = 0.0;
  auto fracture_water = [&] {
    const auto& f = rig.fluid.state();
    double w = 0.0;
    for (Index i = 0; i < rig.sim.cloud().size(); ++i)
      if (f.has_fracture[i]) w += f.fracture_fraction[i] * f.fracture_saturation[i] * rig.sim.cloud().volume[i];
    return w;
  };
  fracture_before = fracture_water();
  for (int k = 0; k < 20; ++k) rig.fluid.advance(k * 1e-4, 1e-4, rig.sim.mesh(), rig.sim.state());
  fracture_after = fracture_water();
  const double after = rig.fluid.water_volume(rig.sim.mesh());
  ASSERT_GT(fracture_after - fracture_before, 0.0) << "the fracture space must take water from the bulk";
  EXPECT_LT(std::abs(after - before), 1e-2 * (fracture_after - fracture_before));
  RecordProperty("water_balance_over_exchanged", std::to_string((after - before) / (fracture_after - fracture_before)));
}

namespace {

// The divergence at every unknown point from the assembled operator L p + d and from
// compute_bulk_rates, for a rough pressure field (mobility varying point to point) with the
// skeleton at rest: the largest difference and the largest value.
template <int Dim>
std::pair<double, double> assembled_vs_explicit_divergence(const Simulation<Dim>& sim, PoreFluid<Dim>& fluid,
                                                           const FluidContext<Dim>& ctx, const FlowStabilization& stab) {
  auto& f = fluid.state();
  const auto& cloud = sim.cloud();
  for (Index i = 0; i < cloud.size(); ++i) {
    if (f.prescribed[i]) continue;
    const Vec<Dim>& x = cloud.position[i];
    const double z = Dim == 3 ? std::cos(50.0 * x[Dim - 1]) : 1.0;
    f.pressure[i] = -6.0e4 + 3.0e4 * std::sin(90.0 * x[0]) * std::cos(70.0 * x[1]) * z + 1.0e4 * ((i * 7919) % 13) / 13.0;
  }
  fluid.apply_images(0.0);  // the layers' pressures from the body's
  update_fluid_constitutive(sim.spec().fluid, ctx, sim.state().crack_width, f);
  compute_potential_gradient(sim.mesh(), ctx, f);
  complete_layer_gradients(ctx, cloud.mirrors, f);
  std::fill(f.volumetric_rate.begin(), f.volumetric_rate.end(), 0.0);
  std::fill(f.source.begin(), f.source.end(), 0.0);
  compute_bulk_rates(sim.mesh(), stab, ctx, f);
  std::vector<Index> unknown(cloud.size(), -1), points;
  for (Index i = 0; i < cloud.size(); ++i)
    if (!f.prescribed[i]) unknown[i] = static_cast<Index>(points.size()), points.push_back(i);
  Eigen::SparseMatrix<double> L;
  Eigen::VectorXd d;
  assemble_bulk_operator(sim.mesh(), stab, ctx, f, cloud.mirrors, unknown, L, d);
  Eigen::VectorXd p(static_cast<Index>(points.size()));
  for (std::size_t r = 0; r < points.size(); ++r) p[r] = f.pressure[points[r]];
  const Eigen::VectorXd div = L * p + d;
  double scale = 0.0, worst = 0.0;
  for (std::size_t r = 0; r < points.size(); ++r) {
    const double explicit_div = -f.rate[points[r]] * f.storage[points[r]];
    scale = std::max(scale, std::abs(explicit_div));
    worst = std::max(worst, std::abs(div[r] - explicit_div));
  }
  return {worst, scale};
}

}  // namespace

TEST(ImplicitBulk, AssembledOperatorIsTheExplicitDivergence) {
  // The sparse operator of the backward-Euler bulk step, applied to a rough unsaturated pressure
  // field, with the water's weight, a pressure face and two symmetry faces, must give the
  // divergence compute_bulk_rates computes, at every unknown point.
  test::Block b = fluid_block(
      "fluid:\n  water: {density: 1000, viscosity: 1.0e-3, bulk_modulus: 2.2e9}\n"
      "  hydraulic_conductivity: 1.0e-7\n  retention: {air_entry_pressure: 5.0e4, n: 1.8}\n",
      14);
  b.extra +=
      "boundaries:\n  - {face: left, symmetry: true}\n  - {face: bottom, symmetry: true}\n"
      "  - {face: top, pressure: -2.0e4}\n";
  FluidRig rig(b);
  rig.ctx.water_weight = Vec<2>(0.0, -9810.0);
  ASSERT_FALSE(rig.sim.cloud().mirrors.empty());
  const auto [worst, scale] = assembled_vs_explicit_divergence(rig.sim, rig.fluid, rig.ctx, rig.stab);
  std::printf("assembled vs explicit divergence: largest difference %.3g of %.3g\n", worst, scale);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(worst, 1e-10 * scale);
}

namespace {

// A saturated (or, with `retention`, unsaturated) 12 x 12 block at 100 kPa drains through its top
// face held at 0, the skeleton at rest, in `steps` steps over `total` (<= 0: 20 explicit stable
// steps); the body's pressures at the end and the span.
std::pair<std::vector<double>, double> drain_block(const std::string& bulk_flow, int steps, double total,
                                                   const std::string& retention = "{model: saturated}",
                                                   const std::string& more_faces = "") {
  test::Block b = fluid_block(
      "fluid:\n  water: {density: 1000, viscosity: 1.0e-3, bulk_modulus: 2.2e9}\n"
      "  permeability: 1.0e-12\n  retention: " +
          retention + "\n  bulk_flow: " + bulk_flow + "\n",
      12);
  b.extra += "boundaries:\n  - {face: top, pressure: 0}\n" + more_faces + "initial:\n  - {pressure: 1.0e5}\n";
  FluidRig rig(b);
  const double limit = rig.fluid.stable_steps(rig.sim.mesh()).bulk;
  if (total <= 0.0) total = 20.0 * limit;
  for (int k = 0; k < steps; ++k) rig.fluid.advance(k * total / steps, total / steps, rig.sim.mesh(), rig.sim.state());
  std::vector<double> body;  // the body's pressures (a reflected face's layer holds 2 p_b - p_image)
  for (Index i = 0; i < rig.sim.cloud().size(); ++i)
    if (rig.sim.cloud().in_body(i)) body.push_back(rig.fluid.state().pressure[i]);
  return {body, total};
}

}  // namespace

TEST(ImplicitBulk, BackwardEulerConvergesToTheExplicitSolutionAndStaysBounded) {
  // Backward Euler in 4 steps (5 stable steps each, where forward Euler would diverge) stays
  // within [0, 100 kPa]; in 16 steps it is closer to the (sub-cycled) explicit solution, by about
  // the factor 4 of a first-order method.
  const auto run = [](const char* bulk_flow, int steps, double total) { return drain_block(bulk_flow, steps, total); };
  const auto [reference, total] = run("explicit", 1, 0.0);  // sub-cycles itself
  const auto coarse = run("implicit", 4, total).first;
  const auto fine = run("implicit", 16, total).first;
  double err_coarse = 0.0, err_fine = 0.0, lowest = 1e300, highest = -1e300, drop = 0.0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    err_coarse = std::max(err_coarse, std::abs(coarse[i] - reference[i]));
    err_fine = std::max(err_fine, std::abs(fine[i] - reference[i]));
    lowest = std::min(lowest, coarse[i]);
    highest = std::max(highest, coarse[i]);
    drop = std::max(drop, 1.0e5 - reference[i]);
  }
  std::printf("explicit drop %.4g Pa; backward Euler error %.4g Pa (4 steps), %.4g Pa (16 steps); range [%.4g, %.4g]\n", drop,
              err_coarse, err_fine, lowest, highest);
  EXPECT_GT(drop, 1.0e4);  // the drainage is under way
  EXPECT_GE(lowest, -1e-6);
  EXPECT_LE(highest, 1.0e5 + 1e-6);
  EXPECT_LT(err_fine, 0.4 * err_coarse);
  EXPECT_LT(err_fine, 0.05 * drop);
}

TEST(ImplicitBulk, IterativeSolversGiveTheDirectSolversPressures) {
  // fluid.bulk_solver: BiCGSTAB with an incomplete LU, and PETSc's KSP where the build has it,
  // solve the backward-Euler system that LU solves exactly: the same pressures to their tolerance
  // (1e-12 of the right-hand side), saturated (one system) and unsaturated (storage and mobility
  // new at every step), with and without a symmetry face (its mirrors take their images'
  // pressures: unknowns the system leaves out).
  std::vector<std::string> solvers{"iterative"};
  if (DistributedSolve::available()) solvers.push_back("petsc");
  const std::string symmetry = "  - {face: left, symmetry: true}\n";
  for (const auto& [retention, faces] :
       std::vector<std::pair<std::string, std::string>>{{"{model: saturated}", ""},
                                                        {"{air_entry_pressure: 5.0e4, n: 1.8}", ""},
                                                        {"{air_entry_pressure: 5.0e4, n: 1.8}", symmetry}}) {
    const auto [direct, total] = drain_block("implicit\n  bulk_solver: direct", 4, 0.0, retention, faces);
    for (const auto& solver : solvers) {
      const auto iterative = drain_block("implicit\n  bulk_solver: " + solver, 4, total, retention, faces).first;
      ASSERT_EQ(direct.size(), iterative.size());
      double worst = 0.0, drop = 0.0;
      for (std::size_t i = 0; i < direct.size(); ++i) {
        worst = std::max(worst, std::abs(iterative[i] - direct[i]));
        drop = std::max(drop, 1.0e5 - direct[i]);
      }
      std::printf("%s%s: %s vs direct, largest difference %.3g Pa of a drop of %.4g Pa\n", retention.c_str(),
                  faces.empty() ? "" : ", symmetric left face", solver.c_str(), worst, drop);
      EXPECT_GT(drop, 1.0e3);
      EXPECT_LT(worst, 1e-6 * drop) << solver;
    }
  }
}

TEST(ImplicitBulk, PetscSolverIsReadExactlyWhereTheBuildHasIt) {
  // Without PETSc the case reader refuses bulk_solver: petsc, naming the key; with it, it reads it.
  const test::Block b = fluid_block(
      "fluid:\n  water: {density: 1000, viscosity: 1.0e-3, bulk_modulus: 2.2e9}\n  permeability: 1.0e-12\n"
      "  retention: {model: saturated}\n  bulk_flow: implicit\n  bulk_solver: petsc\n");
  try {
    const Case c = test::block_case(b);
    EXPECT_TRUE(DistributedSolve::available());
    EXPECT_EQ(c.fluid_numerics.bulk_solver, FluidNumerics::BulkSolver::petsc);
  } catch (const CaseError& e) {
    EXPECT_FALSE(DistributedSolve::available());
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].key, "fluid.bulk_solver");
  }
}

TEST(ImplicitBulk, AssembledOperatorIsTheExplicitDivergence3D) {
  // The same as the 2-D check on a 3-D block with two symmetry faces (a corner of mirrors) and a
  // pressure face.
  test::Block b;
  b.dim = 3;
  b.nx = b.ny = b.nz = 7;
  b.extra =
      "fluid:\n  water: {density: 1000, viscosity: 1.0e-3, bulk_modulus: 2.2e9}\n"
      "  hydraulic_conductivity: 1.0e-7\n  retention: {air_entry_pressure: 5.0e4, n: 1.8}\n"
      "boundaries:\n  - {face: left, symmetry: true}\n  - {face: front, symmetry: true}\n"
      "  - {face: top, pressure: -2.0e4}\n";
  Simulation<3> sim(test::block_case(b));
  PoreFluid<3> fluid(pore_water_setup(sim.spec()), sim.mesh());
  FluidContext<3> ctx{Vec<3>(0.0, -9810.0, 0.0), sim.spec().spacing, sim.spec().material.porosity};
  const FlowStabilization stab = flow_stabilization(3, sim.spec().fluid.stabilization, sim.spec().horizon, 1.0);
  fluid.start(sim.mesh(), sim.state());
  ASSERT_FALSE(sim.cloud().mirrors.empty());
  const auto [worst, scale] = assembled_vs_explicit_divergence(sim, fluid, ctx, stab);
  std::printf("3-D: assembled vs explicit divergence: largest difference %.3g of %.3g\n", worst, scale);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(worst, 1e-10 * scale);
}
