// Per-bond state aligned with Family::neighbor.
#pragma once

#include <vector>

#include "muppm/discretization/family.hpp"

namespace muppm {

struct BondState {
  std::vector<unsigned char> intact;  // rho_ij in {0, 1}, symmetric, never restored (§1)
  std::vector<double> work;           // W_ij (44), J/m^6, identical on (i, j) and (j, i)

  explicit BondState(const Family& family = Family{}) : intact(family.bonds(), 1), work(family.bonds(), 0.0) {}
};

}  // namespace muppm
