// Per-bond state aligned with Family::neighbor.
#pragma once

#include <vector>

#include "muppm/discretization/family.hpp"

namespace muppm {

struct BondState {
  std::vector<unsigned char> intact;  // rho_ij in {0, 1}, symmetric, never restored (§1)
  // 0 for a bond to a point that carries no skeleton (the layer of a traction-free face, §7): it is
  // never intact and never broken (no force, no damage, no crack); 1 for every other bond.
  std::vector<unsigned char> solid;
  std::vector<double> work;  // W_ij (44), J/m^6, identical on (i, j) and (j, i); empty without fracture

  explicit BondState(const Family& family = Family{}, bool breakable = true)
      : intact(family.bonds(), 1), solid(family.bonds(), 1), work(breakable ? family.bonds() : 0, 0.0) {}
  template <class Archive>
  void checkpoint(Archive& ar) {
    ar("intact", intact), ar("solid", solid), ar("work", work);
  }
  // A bond that was part of the skeleton and broke (a pre-crack or breakage).
  bool broken(Index b) const { return solid[b] && !intact[b]; }
};

}  // namespace muppm
