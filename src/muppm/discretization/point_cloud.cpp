#include "muppm/discretization/point_cloud.hpp"

#include <fmt/format.h>

namespace muppm {

namespace {

// Which boundary layer, if any, holds the grid cell k (indices outside [0, n) lie outside the body).
template <int Dim>
int layer_of(const std::array<long, 3>& k, const Case& c, long rows) {
  int outside_axis = -1;
  for (int a = 0; a < Dim; ++a) {
    if (k[a] < 0 || k[a] >= c.points[a]) {
      if (outside_axis >= 0) return -2;  // a corner region outside two faces: not generated
      outside_axis = a;
    }
  }
  if (outside_axis < 0) return -1;
  const int a = outside_axis;
  const int side = k[a] < 0 ? -1 : +1;
  const long depth = side < 0 ? -k[a] : k[a] - c.points[a] + 1;
  if (depth > rows) return -2;
  for (std::size_t b = 0; b < c.boundaries.size(); ++b)
    if (c.boundaries[b].face.axis == a && c.boundaries[b].face.side == side) return static_cast<int>(b);
  return -2;
}

}  // namespace

template <int Dim>
PointCloud<Dim> generate_points(const Case& c) {
  PointCloud<Dim> cloud;
  cloud.spacing = c.spacing;
  cloud.thickness = (Dim == 2) ? c.thickness : 1.0;
  const double dx = c.spacing;
  const double vol = (Dim == 2) ? dx * dx * c.thickness : dx * dx * dx;
  const long rows = c.layer_rows();

  std::array<long, 3> lo{0, 0, 0}, hi{1, 1, 1};
  for (int a = 0; a < Dim; ++a) {
    lo[a] = -rows;
    hi[a] = c.points[a] + rows;
  }
  // Lexicographic order with x fastest keeps neighbours close in memory.
  std::array<long, 3> k{0, 0, 0};
  for (k[2] = lo[2]; k[2] < hi[2]; ++k[2])
    for (k[1] = lo[1]; k[1] < hi[1]; ++k[1])
      for (k[0] = lo[0]; k[0] < hi[0]; ++k[0]) {
        int layer = layer_of<Dim>(k, c, rows);
        if (layer == -2) continue;
        Vec<Dim> x;
        for (int a = 0; a < Dim; ++a) x[a] = c.box.min[a] + (static_cast<double>(k[a]) + 0.5) * dx;
        if (layer == -1) {
          bool removed = false;
          for (const auto& r : c.regions)
            if (r.remove && r.box.contains(x.data(), Dim)) removed = true;
          if (removed) continue;
        }
        cloud.position.push_back(x);
        cloud.volume.push_back(vol);
        cloud.layer.push_back(layer);
      }
  if (cloud.position.empty()) throw Error("the case generates no material points");
  if (cloud.position.size() > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
    throw Error(fmt::format("{} points exceed the index range", cloud.position.size()));
  return cloud;
}

template PointCloud<2> generate_points<2>(const Case&);
template PointCloud<3> generate_points<3>(const Case&);

}  // namespace muppm
