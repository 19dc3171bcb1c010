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

template <int Dim>
Family build_family(const PointCloud<Dim>& cloud, double horizon);

}  // namespace muppm
