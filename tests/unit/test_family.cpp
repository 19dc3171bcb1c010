#include <gtest/gtest.h>

#include <algorithm>

#include "muppm/discretization/family.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

template <int Dim>
void expect_matches_brute_force(const PointCloud<Dim>& cloud, double horizon, const Family& f) {
  for (Index i = 0; i < cloud.size(); ++i) {
    std::vector<Index> expected;
    for (Index j = 0; j < cloud.size(); ++j)
      if (j != i && (cloud.position[j] - cloud.position[i]).norm() <= horizon * (1 + 1e-10)) expected.push_back(j);
    std::vector<Index> got(f.neighbor.begin() + f.begin(i), f.neighbor.begin() + f.end(i));
    ASSERT_EQ(got, expected) << "point " << i;
    for (Index b = f.begin(i); b < f.end(i); ++b) {
      const Index j = f.neighbor[b];
      ASSERT_EQ(f.neighbor[f.reverse[b]], i);
      ASSERT_GE(f.reverse[b], f.begin(j));
      ASSERT_LT(f.reverse[b], f.end(j));
    }
  }
}

}  // namespace

TEST(Family, CellListMatchesBruteForce2D) {
  test::Block b;
  b.nx = 17;
  b.ny = 9;
  b.factor = 3.0;
  b.extra =
      "regions:\n  notch: {box: {min: [0.0, 0.02], max: [0.04, 0.025]}, remove: true}\n"
      "boundaries:\n  - face: right\n    traction: {x: 1}\n";
  Case c = test::block_case(b);
  auto cloud = generate_points<2>(c.grid());
  auto fam = build_family<2>(cloud, c.horizon);
  expect_matches_brute_force<2>(cloud, c.horizon, fam);
}

TEST(Family, CellListMatchesBruteForce3D) {
  test::Block b;
  b.dim = 3;
  b.nx = 9;
  b.ny = 7;
  b.nz = 6;
  b.factor = 2.5;
  Case c = test::block_case(b);
  auto cloud = generate_points<3>(c.grid());
  auto fam = build_family<3>(cloud, c.horizon);
  expect_matches_brute_force<3>(cloud, c.horizon, fam);
}

TEST(Family, InteriorFamilySizesOfAThreeSpacingHorizon) {
  // Grid points within 3 spacings: 28 in 2-D and 122 in 3-D (excluding the point itself).
  test::Block b2;
  b2.nx = b2.ny = 11;
  Case c2 = test::block_case(b2);
  auto cloud2 = generate_points<2>(c2.grid());
  auto fam2 = build_family<2>(cloud2, c2.horizon);
  const Index center2 = 5 * 11 + 5;
  EXPECT_EQ(fam2.end(center2) - fam2.begin(center2), 28);

  test::Block b3;
  b3.dim = 3;
  b3.nx = b3.ny = b3.nz = 7;
  Case c3 = test::block_case(b3);
  auto cloud3 = generate_points<3>(c3.grid());
  auto fam3 = build_family<3>(cloud3, c3.horizon);
  const Index center3 = (3 * 7 + 3) * 7 + 3;
  EXPECT_EQ(fam3.end(center3) - fam3.begin(center3), 122);
}

TEST(Family, BondsExactlyAHorizonLongOnSpacingsThatAreNotBinaryFractions) {
  // Spacings such as 1/60 or 1/150 (Example 2's grid 1) put pairs exactly a horizon apart
  // across cell boundaries with rounding; the cell list must still find every one of them.
  for (double dx : {1.0 / 60, 1.0 / 150, 0.1 / 3}) {
    test::Block b;
    b.nx = 14;
    b.ny = 9;
    b.dx = dx;
    b.factor = 3.0;
    b.extra = "boundaries:\n  - {face: left, traction: {x: 1}}\n  - {face: bottom, traction: {y: 1}}\n";
    Case c = test::block_case(b);
    auto cloud = generate_points<2>(c.grid());
    expect_matches_brute_force<2>(cloud, c.horizon, build_family<2>(cloud, c.horizon));
  }
}
