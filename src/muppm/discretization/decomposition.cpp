#include "muppm/discretization/decomposition.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "muppm/core/error.hpp"

namespace muppm {

namespace {

template <class T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Owners of ids[begin, end) for ranks [first, first + ranks): the cut across the part's longest
// extent gives the lower half of the ranks its share of the points (floor), the rest the others.
// With at least as many points as ranks every rank gets at least one point.
template <int Dim>
void bisect(const PointCloud<Dim>& cloud, std::vector<Index>& ids, std::size_t begin, std::size_t end, int first, int ranks,
            std::vector<int>& owner) {
  if (ranks == 1) {
    for (std::size_t k = begin; k < end; ++k) owner[ids[k]] = first;
    return;
  }
  Vec<Dim> lo = cloud.position[ids[begin]], hi = lo;
  for (std::size_t k = begin; k < end; ++k) {
    lo = lo.cwiseMin(cloud.position[ids[k]]);
    hi = hi.cwiseMax(cloud.position[ids[k]]);
  }
  int axis = 0;
  for (int a = 1; a < Dim; ++a)
    if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
  std::sort(ids.begin() + begin, ids.begin() + end, [&](Index a, Index b) {
    const double xa = cloud.position[a][axis], xb = cloud.position[b][axis];
    return xa < xb || (xa == xb && a < b);
  });
  const int lower = ranks / 2;
  const std::size_t cut = begin + (end - begin) * lower / ranks;
  bisect(cloud, ids, begin, cut, first, lower, owner);
  bisect(cloud, ids, cut, end, first + lower, ranks - lower, owner);
}

// What rank r reads of other ranks' points: the partners of its points' bonds (`partners`, not
// necessarily unique), the images its symmetry-layer points mirror and those its reflected face
// layers copy (formulation.md §7).
template <int Dim>
std::vector<Index> ghosts_of(const PointCloud<Dim>& cloud, std::vector<Index> partners, const Decomposition& d, int r) {
  std::vector<Index> ghosts = std::move(partners);
  const auto add = [&](Index j) {
    if (j >= 0 && d.owner[j] != r) ghosts.push_back(j);
  };
  for (Index i : d.owned[r]) add(cloud.face_image[i]);
  for (const MirrorPair& m : cloud.mirrors)
    if (d.owner[m.point] == r) add(m.image);
  sort_unique(ghosts);
  return ghosts;
}

// The owners by bisection, each rank's points; ghosts, sources and bonds follow.
template <int Dim>
Decomposition split_points(const PointCloud<Dim>& cloud, int ranks) {
  const Index n = cloud.size();
  if (ranks < 1) throw Error(fmt::format("--ranks {}: a decomposition needs at least one rank", ranks));
  if (ranks > n)
    throw Error(
        fmt::format("--ranks {}: more ranks than the case's {} points; every rank must own at least one point (use at "
                    "most {} ranks)",
                    ranks, n, n));
  Decomposition d;
  d.ranks = ranks;
  d.owner.assign(n, 0);
  std::vector<Index> ids(n);
  std::iota(ids.begin(), ids.end(), Index{0});
  bisect(cloud, ids, 0, ids.size(), 0, ranks, d.owner);
  d.owned.assign(ranks, {});
  for (Index i = 0; i < n; ++i) d.owned[d.owner[i]].push_back(i);
  d.ghosts.resize(ranks);
  d.sources.resize(ranks);
  d.bonds.assign(ranks, 0);
  return d;
}

// Rank r's ghosts from its points' partners, the ranks they come from and its bonds.
template <int Dim>
void add_ghosts(const PointCloud<Dim>& cloud, Decomposition& d, int r, std::vector<Index> partners,
                const std::vector<Index>& family_sizes) {
  d.ghosts[r] = ghosts_of(cloud, std::move(partners), d, r);
  for (Index j : d.ghosts[r]) d.sources[r].push_back(d.owner[j]);
  sort_unique(d.sources[r]);
  for (Index i : d.owned[r]) d.bonds[r] += static_cast<std::size_t>(family_sizes[i]);
}

}  // namespace

template <int Dim>
Decomposition decompose(const PointCloud<Dim>& cloud, const Family& family, int ranks) {
  Decomposition d = split_points(cloud, ranks);
  std::vector<Index> sizes(cloud.size());
  for (Index i = 0; i < cloud.size(); ++i) sizes[i] = family.end(i) - family.begin(i);
  for (int r = 0; r < ranks; ++r) {
    std::vector<Index> partners;
    for (Index i : d.owned[r])
      for (Index b = family.begin(i); b < family.end(i); ++b)
        if (d.owner[family.neighbor[b]] != r) partners.push_back(family.neighbor[b]);
    add_ghosts(cloud, d, r, std::move(partners), sizes);
  }
  d.family_sizes = std::move(sizes);
  return d;
}

template <int Dim>
Decomposition decompose(const PointCloud<Dim>& cloud, double horizon, int ranks) {
  Decomposition d = split_points(cloud, ranks);
  FamilyOutline outline = outline_families(cloud, horizon, d.owner, ranks);
  for (int r = 0; r < ranks; ++r) add_ghosts(cloud, d, r, std::move(outline.read_by[r]), outline.sizes);
  d.family_sizes = std::move(outline.sizes);
  return d;
}

std::string describe_decomposition(const Decomposition& d) {
  const int shown = std::min(d.ranks, 16);  // the first ranks in full, then the totals
  std::string text = fmt::format("decomposition: {} rank(s), recursive coordinate bisection by point count\n", d.ranks);
  text += "  rank   points      bonds   ghosts  ghosts/point  bonds held  receives from\n";
  std::size_t points = 0, bonds = 0, ghosts = 0, messages = 0;
  std::size_t min_points = d.owned[0].size(), max_points = 0, max_bonds = 0, max_held = 0;
  for (int r = 0; r < d.ranks; ++r) {
    const std::size_t own = d.owned[r].size(), ghost = d.ghosts[r].size();
    points += own, bonds += d.bonds[r], ghosts += ghost, messages += d.sources[r].size();
    min_points = std::min(min_points, own), max_points = std::max(max_points, own);
    max_bonds = std::max(max_bonds, d.bonds[r]);
    std::size_t held = d.bonds[r];  // a dry run's process holds its ghosts' families too
    for (Index j : d.ghosts[r]) held += static_cast<std::size_t>(d.family_sizes[j]);
    max_held = std::max(max_held, held);
    if (r < shown)
      text += fmt::format("  {:4d} {:8d} {:10d} {:8d} {:13.3f} {:11d}  {} rank(s)\n", r, own, d.bonds[r], ghost,
                          double(ghost) / double(own), held, d.sources[r].size());
  }
  if (shown < d.ranks) text += fmt::format("  ... {} more\n", d.ranks - shown);
  const double mean_points = double(points) / d.ranks, mean_bonds = double(bonds) / d.ranks;
  text += fmt::format(
      "points per rank {} .. {} (max / mean {:.4f}), bonds per rank max / mean {:.4f}; ghosts {} ({:.3f} per owned point); "
      "{} message(s) per exchange; a dry run's process holds at most {} bonds ({:.3f} of the body's: its own points' "
      "and its ghosts' families)",
      min_points, max_points, double(max_points) / mean_points, double(max_bonds) / mean_bonds, ghosts,
      double(ghosts) / double(points), messages, max_held, double(max_held) / double(bonds));
  return text;
}

template Decomposition decompose<2>(const PointCloud<2>&, const Family&, int);
template Decomposition decompose<3>(const PointCloud<3>&, const Family&, int);
template Decomposition decompose<2>(const PointCloud<2>&, double, int);
template Decomposition decompose<3>(const PointCloud<3>&, double, int);

}  // namespace muppm
