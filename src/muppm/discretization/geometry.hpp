// The domain's geometry as the discretization sees it: boxes, named regions, pre-cracks, faces.
#pragma once

#include <array>
#include <string>
#include <vector>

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

// A named part of the domain (docs/case-format.md, `regions`): initial conditions, loads and
// boundary entries act on the points it holds.
struct Region {
  enum class Shape {
    box,         // min <= x <= max
    cylinder,    // within `radius` of the axis through `center` (2-D: a disc), |along the axis| <= length / 2
    half_space,  // (x - point) . normal >= 0
    points,      // the listed point ids (a snapshot's point_id)
  };
  std::string name;
  Shape shape = Shape::box;
  Box box;
  Triple center{0, 0, 0}, normal{0, 0, 0};  // cylinder: its centre; half-space: a point on its plane and its normal
  int axis = 2;                             // cylinder: along x, y or z (2-D: z)
  double radius = 0.0, length = 0.0;        // cylinder (length 0: unbounded)
  std::vector<long> ids;                    // points: sorted
  bool remove = false;                      // points inside are not generated (holes, notches)
  bool no_fail = false;                     // bonds of points inside never break

  // Whether the point `id` at x lies in the region, within `tol` (m) of its surface.
  bool contains(const double* x, long id, int dim, double tol = 0.0) const;
};

// The region of that name (null: none).
inline const Region* find_region(const std::vector<Region>& regions, const std::string& name) {
  for (const auto& r : regions)
    if (r.name == name) return &r;
  return nullptr;
}
// The region an entry names, null for `all` (every point: in_region's convention).
inline const Region* region_or_all(const std::vector<Region>& regions, const std::string& name) {
  return name == "all" ? nullptr : find_region(regions, name);
}

// A pre-crack: a segment from `origin` to origin + edge_a (2-D), or in 3-D the parallelogram
// origin + s edge_a + t edge_b, s, t in [0, 1], or (radius > 0) the disk of that radius about
// `origin` in the plane normal to `normal` (a penny crack). Bonds crossing it are broken at t = 0.
struct Precrack {
  Triple origin{0, 0, 0}, edge_a{0, 0, 0}, edge_b{0, 0, 0};
  Triple normal{0, 0, 0};
  double radius = 0.0;
  bool disk() const { return radius > 0.0; }
};

// A face of the domain box: axis 0..dim-1 and side -1 (min) or +1 (max).
struct Face {
  int axis = 0;
  int side = -1;
  std::string name;
};

}  // namespace muppm
