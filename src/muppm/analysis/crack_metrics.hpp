// Measures the cracks of a run so that branching is a number (docs/crack-analysis.md).
// Cracks are read on the grid of body points (3-D: the mid-plane z slice): along every vertical
// grid line (fixed x) the fractured points form bands, two bands being separate when at least a
// horizon's worth of rows (ceil(delta/dx)) of unfractured points lies between them; bands of
// neighbouring lines that overlap (within one row) belong to the same crack. Written for cracks that run along x, as in the
// paper's four examples.
#pragma once

#include <vector>

#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/solid_state.hpp"

namespace muppm {

struct CrackTip {
  double x = 0.0, y = 0.0;
  int direction = +1;  // +1: the crack ends towards +x here, -1: towards -x
};

struct CrackMetrics {
  int branch_count = 0;                         // most separate damaged bands met by one vertical line
  double length = 0.0;                          // total length of the crack paths (sum over linked band centres)
  std::vector<CrackTip> tips;                   // free ends of crack paths inside the body
  double lead_x = 0.0, lead_y = 0.0;            // the tip furthest along +x (or the rightmost band)
  std::vector<std::pair<double, int>> profile;  // (x of the vertical line, bands met)
  bool any = false;
};

// `grid`: the run's (Case::grid()), whose cells the points sit on.
template <int Dim>
CrackMetrics measure_cracks(const GridSpec& grid, const PointCloud<Dim>& cloud, const SolidState<Dim>& s);

// Rayleigh wave speed of the plane-strain solid: root of (2 - x^2)^2 = 4 sqrt(1 - x^2 k^2) sqrt(1 - x^2),
// x = c_R / c_S, k = c_S / c_P.
double rayleigh_speed(double p_speed, double s_speed);

}  // namespace muppm
