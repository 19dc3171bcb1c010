// Energy-based bond breakage (formulation.md §6): the critical bond energy density (45) per
// dimension, so that breaking every bond across a unit crack dissipates G_cr.
#pragma once

#include <numbers>

namespace muppm {

// 3-D: W_cr = 4 G_cr / (pi d^4) (45); 2-D: W_cr = 3 G_cr / (2 d^3 h). Units J/m^6: a broken pair
// (i, j) dissipates W V_i V_j.
inline double critical_bond_energy(int dim, double g_cr, double horizon, double thickness) {
  const double d3 = horizon * horizon * horizon;
  if (dim == 3) return 4.0 * g_cr / (std::numbers::pi * d3 * horizon);
  return 3.0 * g_cr / (2.0 * d3 * thickness);
}

}  // namespace muppm
