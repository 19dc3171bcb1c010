// Pore pressure around the cracks (docs/crack-analysis.md): the median bulk pressure at the crack
// tips, along the crack paths and in the far field, so that "the pressure rises at the tips and
// falls along the path" is a number.
#pragma once

#include <vector>

#include "muppm/analysis/crack_metrics.hpp"
#include "muppm/discretization/point_cloud.hpp"

namespace muppm {

struct CrackPressures {
  double tips = 0.0;  // median p of body points within one horizon of a crack tip
  double path = 0.0;  // median p of fractured body points farther than two horizons from every tip
  double far = 0.0;   // median p of body points farther than five horizons from every fractured point
  long tip_points = 0, path_points = 0, far_points = 0;
};

template <int Dim>
CrackPressures measure_crack_pressures(const PointCloud<Dim>& cloud, const std::vector<unsigned char>& fractured,
                                       const std::vector<double>& pressure, const std::vector<CrackTip>& tips, double horizon);

}  // namespace muppm
