// Families H_i = { j != i : |X_j - X_i| <= horizon } in CSR form, built with a cell list.
// Every point stores its full family (both directions of each bond), so the bond loops gather.
#pragma once

#include <vector>

#include "muppm/core/types.hpp"
#include "muppm/discretization/point_cloud.hpp"

namespace muppm {

struct Family {
  std::vector<Index> offset;    // bonds of i: [offset[i], offset[i+1])
  std::vector<Index> neighbor;  // j of each bond
  std::vector<Index> reverse;   // the bond (j, i) of each bond (i, j)
  // omega of each bond (formulation.md §1: 1): a function, not an array, so that the bond loops
  // neither store nor load 8 B per bond for it; an influence function would go here.
  static constexpr double influence(Index /*bond*/) { return 1.0; }
  std::vector<double> inverse_length;  // 1 / |xi| of each bond: the bond loops' one division, done once

  Index points() const { return static_cast<Index>(offset.size()) - 1; }
  std::size_t bonds() const { return neighbor.size(); }
  Index begin(Index i) const { return offset[i]; }
  Index end(Index i) const { return offset[i + 1]; }
};

// With `kept`, only the points with kept[i] != 0 get their family (the others an empty range), and
// a bond to a point without one has no reverse (-1): a distributed run's process keeps the bonds
// of its points and ghosts only (docs/architecture.md, "Distributed runs").
template <int Dim>
Family build_family(const PointCloud<Dim>& cloud, double horizon, const std::vector<unsigned char>* kept = nullptr);

// What a decomposition needs of the families without storing them: each point's family size, and
// per part the points outside it that its points' families reach (ascending).
struct FamilyOutline {
  std::vector<Index> sizes;
  std::vector<std::vector<Index>> read_by;
};
template <int Dim>
FamilyOutline outline_families(const PointCloud<Dim>& cloud, double horizon, const std::vector<int>& owner, int parts);

}  // namespace muppm
