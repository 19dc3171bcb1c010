// Per-bond state aligned with Family::neighbor.
#pragma once

#include <vector>

#include "muppm/discretization/family.hpp"

namespace muppm {

struct BondState {
  std::vector<unsigned char> intact;  // rho_ij in {0, 1}, symmetric, never restored (§1)

  explicit BondState(const Family& family = Family{}) : intact(family.bonds(), 1) {}
};

}  // namespace muppm
