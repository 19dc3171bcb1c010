// Fracture pieces of formulation.md §6: crossing tests for pre-cracks, symmetric breakage,
// no-fail points, damage (47), crack width (48)-(49) and the critical bond energy (45).
#include <gtest/gtest.h>

#include "muppm/physics/bond_breakage.hpp"
#include "muppm/physics/crack_reference.hpp"
#include "muppm/physics/micropolar_elastic.hpp"
#include "support/fields.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

TEST(Precrack, SegmentCrossing2D) {
  Precrack c;
  c.origin = {0.0, 0.5, 0};
  c.edge_a = {1.0, 0.0, 0};
  EXPECT_TRUE(crosses<2>(Vec<2>(0.3, 0.4), Vec<2>(0.4, 0.6), c));
  EXPECT_FALSE(crosses<2>(Vec<2>(0.3, 0.6), Vec<2>(0.4, 0.7), c));  // same side
  EXPECT_FALSE(crosses<2>(Vec<2>(1.2, 0.4), Vec<2>(1.3, 0.6), c));  // beyond the crack's end
  EXPECT_FALSE(crosses<2>(Vec<2>(0.1, 0.5), Vec<2>(0.4, 0.5), c));  // parallel
}

TEST(Precrack, ParallelogramCrossing3D) {
  Precrack c;
  c.origin = {0.0, 0.0, 0.5};
  c.edge_a = {1.0, 0.0, 0.0};
  c.edge_b = {0.0, 0.5, 0.0};
  EXPECT_TRUE(crosses<3>(Vec<3>(0.5, 0.25, 0.4), Vec<3>(0.5, 0.25, 0.6), c));
  EXPECT_FALSE(crosses<3>(Vec<3>(0.5, 0.75, 0.4), Vec<3>(0.5, 0.75, 0.6), c));  // outside edge_b
  EXPECT_FALSE(crosses<3>(Vec<3>(0.5, 0.25, 0.6), Vec<3>(0.5, 0.25, 0.7), c));  // above the plane
}

namespace {

test::Block cracked_block(const std::string& extra = "") {
  test::Block b;
  b.nx = 20;
  b.ny = 12;
  b.extra = "fracture:\n  energy_release_rate: 100\n  precracks:\n    - {from: [-0.01, 0.03], to: [0.05, 0.03]}\n" + extra;
  return b;
}

}  // namespace

TEST(Precrack, BreaksExactlyTheBondsCrossingIt) {
  Simulation<2> sim(test::block_case(cracked_block()));
  const auto& X = sim.cloud().position;
  const auto& fam = sim.family();
  long broken = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i)
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Vec<2>& a = X[i];
      const Vec<2>& c = X[fam.neighbor[b]];
      const bool across = (a[1] - 0.03) * (c[1] - 0.03) < 0 && std::min(a[0], c[0]) < 0.05 &&
                          (a[0] + (c[0] - a[0]) * (0.03 - a[1]) / (c[1] - a[1])) <= 0.05;
      EXPECT_EQ(sim.bonds().intact[b] == 0, across) << i << " " << fam.neighbor[b];
      broken += across ? 1 : 0;
      if (across) {
        EXPECT_GT(sim.state().damage[i], 0.0);
      }
    }
  EXPECT_GT(broken, 0);
  EXPECT_EQ(sim.broken_bonds(), broken);
  // A pre-crack's points are fractured by the damage rule (>= D_cr): the two rows that border it
  // along its length, not every point whose family it cuts.
  for (Index i = 0; i < sim.cloud().size(); ++i) EXPECT_EQ(sim.state().fractured[i], sim.state().damage[i] >= 0.35 ? 1 : 0) << i;
  EXPECT_TRUE(sim.state().fractured[test::nearest_point(sim, Vec<2>(0.0225, 0.0275))]);
  EXPECT_TRUE(sim.state().fractured[test::nearest_point(sim, Vec<2>(0.0225, 0.0325))]);
  EXPECT_FALSE(sim.state().fractured[test::nearest_point(sim, Vec<2>(0.0225, 0.0375))]);
  // Far from the crack nothing is damaged.
  EXPECT_EQ(sim.state().damage[test::nearest_point(sim, Vec<2>(0.09, 0.055))], 0.0);
}

// Loaded layers (here a traction) and no-fail regions never fail; a symmetry layer breaks like the
// body it mirrors (a crack in the plane of symmetry runs along its bonds) and takes its image's
// damage and fracture state (its own family is cut off at its outer rows).
TEST(Breakage, BothEndsBreakTogetherAndLoadedLayersNeverFail) {
  auto b = cracked_block("regions:\n  keep: {box: {min: [0.08, 0], max: [0.1, 0.06]}, no_fail: true}\n");
  b.extra += "boundaries:\n  - face: top\n    traction: {y: 1.0e5}\n  - {face: left, symmetry: true}\n";
  Simulation<2> sim(test::block_case(b));
  auto& bonds = const_cast<BondState&>(sim.bonds());
  const auto& fam = sim.family();
  // Work above W_cr on one direction of every bond only.
  for (Index i = 0; i < sim.cloud().size(); ++i)
    for (Index k = fam.begin(i); k < fam.end(i); ++k)
      if (i < fam.neighbor[k]) bonds.work[k] = 2.0 * sim.fracture_params().critical_work;
  Breakage broken;
  break_bonds(sim.cloud(), fam, bonds, sim.state(), sim.fracture_params(), broken);
  EXPECT_GT(broken.bonds, 0);
  for (Index i = 0; i < sim.cloud().size(); ++i)
    for (Index k = fam.begin(i); k < fam.end(i); ++k) {
      const Index j = fam.neighbor[k];
      EXPECT_EQ(bonds.intact[k], bonds.intact[fam.reverse[k]]);
      const bool may_fail = sim.state().can_fail[i] && sim.state().can_fail[j];
      if (!may_fail) {
        EXPECT_EQ(bonds.intact[k], 1);
      }
    }
  long symmetric = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    const bool mirror = !sim.cloud().in_body(i) && sim.cloud().position[i][0] < 0.0 && sim.cloud().position[i][1] < 0.06;
    symmetric += mirror ? 1 : 0;
    if (mirror) {
      EXPECT_EQ(sim.state().can_fail[i], 1) << i;
    } else if (!sim.cloud().in_body(i) || sim.cloud().position[i][0] > 0.08) {
      EXPECT_EQ(sim.state().can_fail[i], 0) << i;
    }
  }
  EXPECT_GT(symmetric, 0);
  ASSERT_FALSE(sim.cloud().mirrors.empty());
  long fractured_mirrors = 0;
  for (const MirrorPair& m : sim.cloud().mirrors) {
    EXPECT_EQ(sim.state().damage[m.point], sim.state().damage[m.image]) << m.point;
    EXPECT_EQ(sim.state().fractured[m.point], sim.state().fractured[m.image]) << m.point;
    fractured_mirrors += sim.state().fractured[m.point];
  }
  EXPECT_GT(fractured_mirrors, 0);  // the pre-crack crosses the plane
}

TEST(Damage, IsTheBrokenShareOfTheFamily) {
  test::Block b;
  b.nx = b.ny = 11;
  b.extra = "fracture: {energy_release_rate: 100}\n";
  Simulation<2> sim(test::block_case(b));
  auto& bonds = const_cast<BondState&>(sim.bonds());
  const auto& fam = sim.family();
  const Index c = test::nearest_point(sim, test::box_center(sim));
  Index broken = 0;
  for (Index k = fam.begin(c); k < fam.end(c); ++k)
    if (sim.cloud().position[fam.neighbor[k]][1] > sim.cloud().position[c][1]) {  // the upper half
      bonds.intact[k] = bonds.intact[fam.reverse[k]] = 0;
      ++broken;
    }
  auto& s = const_cast<SolidState<2>&>(sim.state());
  update_damage(sim.mesh(), s, sim.fracture_params());
  EXPECT_NEAR(s.damage[c], double(broken) / (fam.end(c) - fam.begin(c)), 1e-14);  // uniform volumes
  EXPECT_EQ(s.fractured[c], s.damage[c] >= 0.35 ? 1 : 0);
}

TEST(CrackWidth, BondMeanOpeningIsTheJumpTimesTheMeanCosine) {
  Simulation<2> sim(test::block_case(cracked_block()));
  const double jump = 1e-4;
  for (Index i = 0; i < sim.cloud().size(); ++i)
    if (sim.cloud().position[i][1] > 0.03) sim.state().displacement[i][1] = jump;
  sim.update_fracture_output();
  double largest = 0.0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    const double w = sim.state().crack_width[i];
    EXPECT_LE(w, jump * (1 + 1e-12));
    EXPECT_GE(w, 0.0);
    if (!sim.state().fractured[i]) {
      EXPECT_EQ(w, 0.0);
    }
    largest = std::max(largest, w);
  }
  // The mean of jump * |xi_y| / |xi| over the bonds crossing the line: between jump/2 and jump.
  EXPECT_GT(largest, 0.5 * jump);
}

TEST(CrackWidth, NormalOpeningIsTheJumpAcrossTheCrack) {
  // (49'): projected on the mean direction of the broken bonds, every broken bond of a point on a
  // rigidly opened pre-crack reports the jump itself, where (48) reports jump x its cosine to the
  // normal. Away from the pre-crack's ends and the free left face (a horizon from each) the broken
  // bonds are symmetric about the normal and the width is the jump; everywhere it is at most the
  // jump, and at least (48)'s.
  Simulation<2> paper(test::block_case(cracked_block()));
  Simulation<2> sim(test::block_case(cracked_block("  crack_width: normal\n")));
  const double jump = 1e-4, delta = 0.015;
  for (auto* s : {&paper, &sim}) {
    for (Index i = 0; i < s->cloud().size(); ++i)
      if (s->cloud().position[i][1] > 0.03) s->state().displacement[i][1] = jump;
    s->update_fracture_output();
  }
  int interior = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    const double w = sim.state().crack_width[i], x = sim.cloud().position[i][0];
    EXPECT_LE(w, jump * (1 + 1e-12));
    EXPECT_GE(w, paper.state().crack_width[i] * (1 - 1e-12));
    if (!sim.state().fractured[i]) continue;
    if (x > delta && x < 0.05 - delta) {
      EXPECT_NEAR(w, jump, 1e-12 * jump) << "point " << i << " at x = " << x;
      EXPECT_LT(paper.state().crack_width[i], 0.9 * jump);  // (48): the mean cosine
      ++interior;
    }
  }
  EXPECT_EQ(interior, 8);  // two rows of four
}

TEST(CriticalBondEnergy, GridCalibrationDissipatesGcrOnEveryGrid) {
  // Counting the crossing pairs directly (as a family would) with the grid-calibrated W_cr gives
  // G_cr exactly for any horizon / spacing; the continuum (45) misses by the grid's quadrature
  // error, which changes sign and size with d/dx (2-D: 0, -6.25 %, +4.4 % at 3, 4, 5).
  const double g = 100.0, h = 0.7;
  for (int dim : {2, 3})
    for (double ratio : {3.0, 3.015, 4.0, 5.0}) {
      const double dx = 0.01, delta = ratio * dx;
      const double vol = dim == 2 ? dx * dx * h : dx * dx * dx;
      long pairs = 0;
      const int r = 6;
      for (int k = 0; k < r; ++k)
        for (int m = 0; m < r; ++m)
          for (int a = -r; a <= r; ++a)
            for (int c = (dim == 3 ? -r : 0); c <= (dim == 3 ? r : 0); ++c) {
              const Vec<3> xi((a * dx), (c * dx), (k + m + 1) * dx);
              if (xi.squaredNorm() <= delta * delta * (1 + 1e-10)) ++pairs;
            }
      const double area = dim == 2 ? dx * h : dx * dx;
      const double grid = grid_critical_bond_energy(dim, g, delta, dx, h) * pairs * vol * vol / area;
      const double continuum = critical_bond_energy(dim, g, delta, h) * pairs * vol * vol / area;
      EXPECT_NEAR(grid / g, 1.0, 1e-12) << dim << "-D, d/dx = " << ratio;
      if (dim == 2 && ratio == 4.0) {
        EXPECT_NEAR(continuum / g, 0.9375, 1e-9);
      }
      if (dim == 2 && ratio == 5.0) {
        EXPECT_NEAR(continuum / g, 1.044, 1e-9);
      }
      if (dim == 3 && ratio == 3.0) {
        EXPECT_NEAR(continuum / g, 1.1003, 1e-4);
      }
    }
}

TEST(CriticalBondEnergy, PairsAcrossAPlaneAddUpToGcr) {
  // Sum of W_cr V_i V_j over grid pairs across a plane per unit area, against G_cr (45).
  const double g = 100.0, dx = 1.0, delta = 3.0 * dx, h = 1.0;
  for (int dim : {2, 3}) {
    const double wcr = critical_bond_energy(dim, g, delta, h);
    const double vol = dim == 2 ? dx * dx * h : dx * dx * dx;
    double sum = 0.0;
    const int r = 3;
    // A point at height (k + 1/2) dx below the plane z = 0 pairs with points above within delta.
    for (int k = 0; k < r; ++k)
      for (int a = -r; a <= r; ++a)
        for (int c = (dim == 3 ? -r : 0); c <= (dim == 3 ? r : 0); ++c)
          for (int m = 0; m < r; ++m) {
            const double dz = (k + 0.5) + (m + 0.5);
            if (a * a + c * c + dz * dz <= delta * delta * (1 + 1e-12)) sum += wcr * vol * vol;
          }
    const double per_area = sum / (dim == 2 ? dx * h : dx * dx);
    std::printf("%d-D: pairs across a plane dissipate %.4g J/m^2 for G_cr = %g (%+.1f %%)\n", dim, per_area, g,
                100 * (per_area / g - 1));
    EXPECT_NEAR(per_area / g, 1.0, 0.15);
  }
}

// (46a)-(46b): the reference state of a crack pressure is the uniform compression -dp n (x) n, and
// its strain is the one the skeleton's law (22) turns back into it, in plane strain and in 3-D.
template <int Dim>
void reference_strain_test() {
  const MicropolarElastic law{6.7e9, 1.13e10, 5.0e9, 0.15};
  Vec<Dim> normal = Vec<Dim>::Zero();
  normal[0] = 0.6;
  normal[1] = 0.8;
  const Mat<Dim> sigma = crack_reference_stress<Dim>(2.5e6, normal);
  EXPECT_NEAR(normal.dot(sigma * normal), -2.5e6, 1e-6);
  const Mat<Dim> eps = isotropic_elastic_strain<Dim>(sigma, law.lambda, law.mu);
  EXPECT_LT((law.stress<Dim>(eps, Mat<Dim>::Zero()) - sigma).norm(), 1e-9 * sigma.norm());
  EXPECT_LT((eps - eps.transpose()).norm(), 1e-20);
}
TEST(CrackReference, StrainIsTheLawsInverseOfTheStress2D) { reference_strain_test<2>(); }
TEST(CrackReference, StrainIsTheLawsInverseOfTheStress3D) { reference_strain_test<3>(); }
