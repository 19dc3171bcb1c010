// The spatial decomposition of the points over R ranks for distributed runs (docs/architecture.md,
// "Distributed runs"): recursive coordinate bisection by point count, and per rank the ghost
// points its bond passes read (family partners owned elsewhere, and the images its mirror points
// copy). Deterministic: the same cloud and R give the same owners on any machine.
#pragma once

#include <string>
#include <vector>

#include "muppm/core/types.hpp"
#include "muppm/discretization/family.hpp"
#include "muppm/discretization/point_cloud.hpp"

namespace muppm {

struct Decomposition {
  int ranks = 1;
  std::vector<int> owner;                  // per point: the rank that owns it
  std::vector<std::vector<Index>> owned;   // per rank: its points, ascending global id
  std::vector<std::vector<Index>> ghosts;  // per rank: the points it reads and does not own, ascending
  std::vector<std::vector<int>> sources;   // per rank: the ranks that own its ghosts, ascending

  // Directed bonds of the rank's owned points: the work of its bond passes.
  std::vector<std::size_t> bonds;
  std::vector<Index> family_sizes;  // per point: its family's bonds (a run's whole bond order)
};

// Splits the points into `ranks` parts of equal count (within one point) by recursive coordinate
// bisection: each cut halves the part's ranks across its longest extent, at the point count the
// halves' ranks ask for (ties in the coordinate go by global id). Ghosts from `family` and the
// cloud's mirror and face images. Errors: ranks < 1, more ranks than points.
template <int Dim>
Decomposition decompose(const PointCloud<Dim>& cloud, const Family& family, int ranks);
// The same decomposition from the cloud and the horizon, without storing the families (a
// distributed run decomposes before it builds only its own points' families).
template <int Dim>
Decomposition decompose(const PointCloud<Dim>& cloud, double horizon, int ranks);

// The decomposition's figures for `muppm check --ranks`: per rank owned points, bonds, ghosts and
// the ranks it receives from, with the totals (imbalance, ghosts per owned point, messages per
// exchange).
std::string describe_decomposition(const Decomposition& d);

}  // namespace muppm
