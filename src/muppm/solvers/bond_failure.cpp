#include "muppm/solvers/bond_failure.hpp"

#include <algorithm>

namespace muppm {

namespace {

// One process's broken points, for the gather.
struct PointBreakage {
  Index point;
  int lost;
  double released;
};

// The whole body's breakage from each process's own points', summed in point order as one
// process sums them.
void gather_breakage(Breakage& b) {
  std::vector<PointBreakage> mine;
  mine.reserve(b.points.size());
  for (Index i : b.points) mine.push_back({i, b.lost_per_point[i], b.released_per_point[i]});
  std::vector<PointBreakage> all = processes::gather_all(mine);
  std::sort(all.begin(), all.end(), [](const PointBreakage& x, const PointBreakage& y) { return x.point < y.point; });
  b.reset();
  for (const PointBreakage& p : all) {
    b.points.push_back(p.point);
    b.bonds += p.lost;
    b.released += p.released;
  }
}

}  // namespace

template <int Dim>
void BondFailure<Dim>::start(const PointCloud<Dim>& cloud, const Family& family, BondState& bonds, SolidState<Dim>& s,
                             const PointExchange* exchange) {
  apply_precracks(cloud, family, bonds, s, precracks_);
  if (!exchange || !exchange->own_families_only()) {
    for (Index b = 0; b < static_cast<Index>(bonds.intact.size()); ++b) broken_bonds_ += bonds.broken(b) ? 1 : 0;
    return;
  }
  long own = 0;
  for (Index i : exchange->owned())
    for (Index b = family.begin(i); b < family.end(i); ++b) own += bonds.broken(b) ? 1 : 0;
  broken_bonds_ += processes::total(own);
}

template <int Dim>
const std::vector<Index>& BondFailure<Dim>::advance(const PointCloud<Dim>& cloud, const Family& family, BondState& bonds,
                                                    const SolidState<Dim>& s, const PointExchange* exchange) {
  if (!exchange) {
    break_bonds(cloud, family, bonds, s, params_, breakage_);
  } else {
    breakage_.reset();
    const bool here = find_critical_points(family, bonds, s, params_.critical_work, breakage_.at_critical, &exchange->owned());
    if (processes::largest(here ? 1 : 0) == 0) return breakage_.points;
    if (exchange->own_families_only()) {
      exchange->share_ghosts(breakage_.at_critical);
      exchange->share_ghost_bonds(bonds.work);
      break_critical_pairs(cloud, family, bonds, s, params_, breakage_, &exchange->owned());
      gather_breakage(breakage_);
    } else {
      exchange->share(breakage_.at_critical);
      exchange->share_bonds(bonds.work);
      break_critical_pairs(cloud, family, bonds, s, params_, breakage_);
    }
  }
  broken_bonds_ += breakage_.bonds;
  dissipated_ += breakage_.released;
  return breakage_.points;
}

template class BondFailure<2>;
template class BondFailure<3>;

}  // namespace muppm
