// The domain's geometry as the discretization sees it: boxes, named regions, pre-cracks, faces.
#pragma once

#include <array>
#include <string>

namespace muppm {

using Triple = std::array<double, 3>;

struct Box {
  Triple min{0, 0, 0}, max{0, 0, 0};
  bool contains(const double* x, int dim, double tol = 0.0) const {
    for (int a = 0; a < dim; ++a)
      if (x[a] < min[a] - tol || x[a] > max[a] + tol) return false;
    return true;
  }
};

struct Region {
  std::string name;
  Box box;
  bool remove = false;   // points inside are not generated (holes, notches)
  bool no_fail = false;  // bonds of points inside never break
};

// A pre-crack: a segment from `origin` to origin + edge_a (2-D), or the parallelogram
// origin + s edge_a + t edge_b, s, t in [0, 1] (3-D). Bonds crossing it are broken at t = 0.
struct Precrack {
  Triple origin{0, 0, 0}, edge_a{0, 0, 0}, edge_b{0, 0, 0};
};

// A face of the domain box: axis 0..dim-1 and side -1 (min) or +1 (max).
struct Face {
  int axis = 0;
  int side = -1;
  std::string name;
};

}  // namespace muppm
