#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "muppm/core/error.hpp"
#include "muppm/discretization/decomposition.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

template <int Dim>
struct Discretised {
  PointCloud<Dim> cloud;
  Family family;
};

template <int Dim>
Discretised<Dim> discretise(const test::Block& b) {
  const Case c = test::block_case(b);
  Discretised<Dim> d{generate_points<Dim>(c.grid()), {}};
  d.family = build_family<Dim>(d.cloud, c.horizon);
  return d;
}

// A block with a symmetry face (mirrors with images) and a loaded face (a layer), so that the
// ghosts include images as well as bond partners.
test::Block block_with_layers(int dim) {
  test::Block b;
  b.dim = dim;
  b.nx = dim == 2 ? 23 : 9;
  b.ny = dim == 2 ? 11 : 7;
  b.nz = 6;
  b.extra = "boundaries:\n  - {face: left, symmetry: true}\n  - {face: right, traction: {x: 1}}\n";
  return b;
}

// Each point has one owner, the lists agree with it, every rank owns points and the counts are
// equal up to one point per level of bisection.
void expect_a_partition(const Decomposition& d, Index points) {
  ASSERT_EQ(static_cast<Index>(d.owner.size()), points);
  std::size_t total = 0, least = d.owned[0].size(), most = 0;
  for (int r = 0; r < d.ranks; ++r) {
    const auto& own = d.owned[r];
    ASSERT_FALSE(own.empty()) << "rank " << r;
    EXPECT_TRUE(std::is_sorted(own.begin(), own.end()));
    for (Index i : own) ASSERT_EQ(d.owner[i], r);
    total += own.size();
    least = std::min(least, own.size());
    most = std::max(most, own.size());
  }
  EXPECT_EQ(total, static_cast<std::size_t>(points));
  int levels = 0;
  while ((1 << levels) < d.ranks) ++levels;
  EXPECT_LE(most - least, static_cast<std::size_t>(std::max(1, levels))) << d.ranks << " ranks";
}

// A rank's ghosts are exactly what it reads and does not own: the partners of its points' bonds
// and the images of its mirrors and reflected layer points; its sources are their owners.
template <int Dim>
void expect_ghosts_are_what_it_reads(const Discretised<Dim>& m, const Decomposition& d) {
  for (int r = 0; r < d.ranks; ++r) {
    std::set<Index> read;
    for (Index i : d.owned[r]) {
      for (Index b = m.family.begin(i); b < m.family.end(i); ++b) read.insert(m.family.neighbor[b]);
      if (m.cloud.face_image[i] >= 0) read.insert(m.cloud.face_image[i]);
    }
    for (const MirrorPair& p : m.cloud.mirrors)
      if (d.owner[p.point] == r) read.insert(p.image);
    std::vector<Index> expected;
    std::set<int> sources;
    for (Index j : read)
      if (d.owner[j] != r) expected.push_back(j), sources.insert(d.owner[j]);
    EXPECT_EQ(d.ghosts[r], expected) << "rank " << r;
    EXPECT_EQ(d.sources[r], std::vector<int>(sources.begin(), sources.end())) << "rank " << r;
    std::size_t bonds = 0;
    for (Index i : d.owned[r]) bonds += static_cast<std::size_t>(m.family.end(i) - m.family.begin(i));
    EXPECT_EQ(d.bonds[r], bonds);
  }
}

// The families kept for one rank's points and ghosts are the whole families' there, the others
// empty, and a bond's reverse is the whole family's where both ends are kept, none (-1) elsewhere.
template <int Dim>
void expect_kept_families_are_the_whole_ones(const Discretised<Dim>& m, double horizon, const Decomposition& d, int r) {
  std::vector<unsigned char> kept(m.cloud.size(), 0);
  for (Index i : d.owned[r]) kept[i] = 1;
  for (Index i : d.ghosts[r]) kept[i] = 1;
  const Family part = build_family<Dim>(m.cloud, horizon, &kept);
  ASSERT_EQ(part.points(), m.family.points());
  std::size_t bonds = 0;
  for (Index i = 0; i < m.cloud.size(); ++i) {
    if (!kept[i]) {
      ASSERT_EQ(part.end(i), part.begin(i)) << "point " << i;
      continue;
    }
    ASSERT_EQ(part.end(i) - part.begin(i), m.family.end(i) - m.family.begin(i)) << "point " << i;
    for (Index k = 0; k < part.end(i) - part.begin(i); ++k) {
      const Index b = part.begin(i) + k, whole = m.family.begin(i) + k;
      const Index j = part.neighbor[b];
      ASSERT_EQ(j, m.family.neighbor[whole]);
      ASSERT_EQ(part.inverse_length[b], m.family.inverse_length[whole]);
      if (kept[j])
        ASSERT_EQ(part.reverse[b] - part.begin(j), m.family.reverse[whole] - m.family.begin(j));
      else
        ASSERT_EQ(part.reverse[b], -1);
    }
    bonds += static_cast<std::size_t>(part.end(i) - part.begin(i));
  }
  EXPECT_EQ(part.bonds(), bonds);
}

template <int Dim>
void check_rank_counts(const test::Block& b) {
  const auto m = discretise<Dim>(b);
  const double horizon = test::block_case(b).horizon;
  ASSERT_FALSE(m.cloud.mirrors.empty());
  for (int ranks : {1, 2, 3, 4, 5, 7, 8, 13}) {
    SCOPED_TRACE(ranks);
    const Decomposition d = decompose(m.cloud, m.family, ranks);
    expect_a_partition(d, m.cloud.size());
    expect_ghosts_are_what_it_reads(m, d);
    // Without the families (a distributed run decomposes before it builds its own): the same.
    const Decomposition outlined = decompose(m.cloud, horizon, ranks);
    EXPECT_EQ(outlined.owner, d.owner);
    EXPECT_EQ(outlined.ghosts, d.ghosts);
    EXPECT_EQ(outlined.sources, d.sources);
    EXPECT_EQ(outlined.bonds, d.bonds);
    EXPECT_EQ(outlined.family_sizes, d.family_sizes);
    for (int r = 0; r < ranks; r += 3) expect_kept_families_are_the_whole_ones(m, horizon, d, r);
  }
}

}  // namespace

TEST(Decomposition, EveryRankOwnsAnEqualShareAndReadsItsGhosts2D) { check_rank_counts<2>(block_with_layers(2)); }

TEST(Decomposition, EveryRankOwnsAnEqualShareAndReadsItsGhosts3D) { check_rank_counts<3>(block_with_layers(3)); }

// Two ranks cut the block across its longest extent: every point of one lies on one side of
// every point of the other, and the ghosts are the rows within a horizon of the cut.
TEST(Decomposition, TwoRanksCutAcrossTheLongestExtent) {
  test::Block b;
  b.nx = 40;
  b.ny = 10;
  const auto m = discretise<2>(b);
  const Decomposition d = decompose(m.cloud, m.family, 2);
  double left_max = -1e9, right_min = 1e9;
  for (Index i : d.owned[0]) left_max = std::max(left_max, m.cloud.position[i][0]);
  for (Index i : d.owned[1]) right_min = std::min(right_min, m.cloud.position[i][0]);
  EXPECT_LT(left_max, right_min);
  EXPECT_EQ(d.owned[0].size(), 200u);
  EXPECT_EQ(d.ghosts[0].size(), 30u);  // 3 rows of 10 within the horizon (3 spacings) of the cut
  EXPECT_EQ(d.ghosts[1].size(), 30u);
}

TEST(Decomposition, ABadRankCountIsRefusedWithItsReason) {
  test::Block b;
  b.nx = 4;
  b.ny = 3;
  const auto m = discretise<2>(b);
  const auto message = [&](int ranks) {
    try {
      decompose(m.cloud, m.family, ranks);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(0).find("at least one rank"), std::string::npos);
  EXPECT_NE(message(13).find("more ranks than the case's 12 points"), std::string::npos);
  EXPECT_EQ(decompose(m.cloud, m.family, 12).owned[11].size(), 1u);
}
