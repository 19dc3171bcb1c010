#include <gtest/gtest.h>

#include "muppm/discretization/point_cloud.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

TEST(PointCloud, BodyOnlyWithoutLoads) {
  test::Block b;
  b.nx = 12;
  b.ny = 7;
  auto cloud = generate_points<2>(test::block_case(b).grid());
  EXPECT_EQ(cloud.size(), 12 * 7);
  EXPECT_DOUBLE_EQ(cloud.volume[0], 0.005 * 0.005);
  EXPECT_NEAR(cloud.position[0][0], 0.0025, 1e-15);
  EXPECT_NEAR(cloud.position[1][0], 0.0075, 1e-15);  // x runs fastest
}

TEST(PointCloud, LayersOutsideLoadedFacesOnly) {
  test::Block b;
  b.nx = 12;
  b.ny = 7;
  b.extra = "boundaries:\n  - face: top\n    traction: {y: 1}\n  - face: left\n    displacement: {x: 0}\n";
  Case c = test::block_case(b);
  auto cloud = generate_points<2>(c.grid());
  // 3 rows (horizon 3 dx) outside top (12 wide) and left (7 tall), no corner block.
  EXPECT_EQ(cloud.size(), 12 * 7 + 3 * 12 + 3 * 7);
  int top = 0, left = 0;
  for (Index i = 0; i < cloud.size(); ++i) {
    if (cloud.layer[i] == 0) {
      ++top;
      EXPECT_GT(cloud.position[i][1], 7 * 0.005);
      EXPECT_LT(cloud.position[i][1], 10 * 0.005);
    }
    if (cloud.layer[i] == 1) {
      ++left;
      EXPECT_LT(cloud.position[i][0], 0.0);
    }
  }
  EXPECT_EQ(top, 36);
  EXPECT_EQ(left, 21);
}

TEST(PointCloud, RemovedRegionsAndThreeD) {
  test::Block b;
  b.dim = 3;
  b.nx = b.ny = b.nz = 6;
  b.extra = "regions:\n  hole: {box: {min: [0.0, 0.0, 0.0], max: [0.01, 0.01, 0.01]}, remove: true}\n";
  auto cloud = generate_points<3>(test::block_case(b).grid());
  EXPECT_EQ(cloud.size(), 216 - 8);
  EXPECT_DOUBLE_EQ(cloud.volume[0], 0.005 * 0.005 * 0.005);
}
