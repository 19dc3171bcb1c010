#include "muppm/solvers/bond_failure.hpp"

namespace muppm {

template <int Dim>
void BondFailure<Dim>::start(const PointCloud<Dim>& cloud, const Family& family, BondState& bonds, SolidState<Dim>& s) {
  apply_precracks(cloud, family, bonds, s, precracks_);
  for (Index b = 0; b < static_cast<Index>(bonds.intact.size()); ++b) broken_bonds_ += bonds.broken(b) ? 1 : 0;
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
    exchange->share(breakage_.at_critical);
    exchange->share_bonds(bonds.work);
    break_critical_pairs(cloud, family, bonds, s, params_, breakage_);
  }
  broken_bonds_ += breakage_.bonds;
  dissipated_ += breakage_.released;
  return breakage_.points;
}

template class BondFailure<2>;
template class BondFailure<3>;

}  // namespace muppm
