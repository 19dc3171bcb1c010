#include "muppm/discretization/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace muppm {

bool Region::contains(const double* x, long id, int dim, double tol) const {
  switch (shape) {
    case Shape::box:
      return box.contains(x, dim, tol);
    case Shape::cylinder: {
      double radial2 = 0.0, along = 0.0;
      for (int a = 0; a < dim; ++a) {
        const double d = x[a] - center[a];
        if (a == axis)
          along = d;
        else
          radial2 += d * d;
      }
      return std::sqrt(radial2) <= radius + tol && (length <= 0.0 || std::abs(along) <= 0.5 * length + tol);
    }
    case Shape::half_space: {
      double side = 0.0;
      for (int a = 0; a < dim; ++a) side += (x[a] - center[a]) * normal[a];
      return side >= -tol;
    }
    case Shape::points:
      return std::binary_search(ids.begin(), ids.end(), id);
  }
  return false;
}

}  // namespace muppm
