#include "muppm/discretization/point_cloud.hpp"

#include <fmt/format.h>

#include <limits>
#include <unordered_map>

#include "muppm/core/error.hpp"

namespace muppm {

namespace {

// Which boundary layer, if any, holds the grid cell k (indices outside [0, n) lie outside the body).
// A cell outside two (or three) faces is generated only when one of them is a symmetry face and
// all of them have layers: it belongs to the symmetry layer, as the mirror image of the other
// face's layer; or when all of them are reflected rollers (moving mirrors): it belongs to the
// first, the image of a body point across all of them (formulation.md §7). Other corners are not
// generated.
// The entry of face (axis a, side) whose region holds the foot of x on the face (x moved along
// the axis onto it), -2 if none.
template <int Dim>
int face_entry(const GridSpec& c, int a, int side, Vec<Dim> x) {
  x[a] = side < 0 ? c.box.min[a] : c.box.max[a];
  for (std::size_t b = 0; b < c.layers.size(); ++b) {
    const LayerFace& l = c.layers[b];
    if (l.face.axis == a && l.face.side == side && (!l.region || l.region->contains(x.data(), -1, Dim, 1e-9 * c.spacing)))
      return static_cast<int>(b);
  }
  return -2;
}

template <int Dim>
int layer_of(const std::array<long, 3>& k, const Vec<Dim>& x, const GridSpec& c, long rows) {
  int layer = -1, outside = 0;
  bool symmetric = false, rollers = true;
  for (int a = 0; a < Dim; ++a) {
    if (k[a] >= 0 && k[a] < c.points[a]) continue;
    const int side = k[a] < 0 ? -1 : +1;
    const long depth = side < 0 ? -k[a] : k[a] - c.points[a] + 1;
    if (depth > rows) return -2;
    const int found = face_entry<Dim>(c, a, side, x);
    if (found < 0) return -2;
    ++outside;
    const bool sym = c.layers[found].symmetry;
    if (layer < 0 || (sym && !symmetric)) layer = found;
    symmetric = symmetric || sym;
    rollers = rollers && c.layers[found].roller;
  }
  if (outside > 1 && !symmetric && !rollers) return -2;
  return layer;
}

}  // namespace

template <int Dim>
PointCloud<Dim> generate_points(const GridSpec& c) {
  PointCloud<Dim> cloud;
  cloud.spacing = c.spacing;
  cloud.thickness = (Dim == 2) ? c.thickness : 1.0;
  const double dx = c.spacing;
  const double vol = (Dim == 2) ? dx * dx * c.thickness : dx * dx * dx;
  const long rows = c.layer_rows;

  std::array<long, 3> lo{0, 0, 0}, hi{1, 1, 1};
  for (int a = 0; a < Dim; ++a) {
    lo[a] = -rows;
    hi[a] = c.points[a] + rows;
  }
  // Lexicographic order with x fastest keeps neighbours close in memory.
  std::array<long, 3> k{0, 0, 0};
  std::unordered_map<long long, Index> index_of;  // grid cell -> point, for the mirror images
  std::vector<std::array<long, 3>> cell_of_point;
  auto key = [&](const std::array<long, 3>& cell) {
    long long h = 0;
    for (int a = 2; a >= 0; --a) h = h * (c.points[a] + 2 * rows + 1) + (cell[a] + rows);
    return h;
  };
  for (k[2] = lo[2]; k[2] < hi[2]; ++k[2])
    for (k[1] = lo[1]; k[1] < hi[1]; ++k[1])
      for (k[0] = lo[0]; k[0] < hi[0]; ++k[0]) {
        Vec<Dim> x;
        for (int a = 0; a < Dim; ++a) x[a] = c.box.min[a] + (static_cast<double>(k[a]) + 0.5) * dx;
        const int layer = layer_of<Dim>(k, x, c, rows);
        if (layer == -2) continue;
        if (layer == -1) {
          bool removed = false;
          for (const auto& r : c.removed)
            if (r.contains(x.data(), -1, Dim)) removed = true;
          if (removed) continue;
        }
        index_of[key(k)] = static_cast<Index>(cloud.position.size());
        cell_of_point.push_back(k);
        cloud.position.push_back(x);
        cloud.volume.push_back(vol);
        cloud.layer.push_back(layer);
      }
  // Symmetry layers: each point's image is its cell reflected across every symmetry face it lies
  // outside of (two faces at a corner).
  for (Index i = 0; i < static_cast<Index>(cloud.position.size()); ++i) {
    const int layer = cloud.layer[i];
    if (layer < 0 || !c.layers[layer].symmetry) continue;
    std::array<long, 3> image = cell_of_point[i];
    unsigned axes = 0;
    for (const auto& b : c.layers) {
      const int a = b.face.axis;
      const bool outside = b.face.side < 0 ? image[a] < 0 : image[a] >= c.points[a];
      if (!b.symmetry || !outside) continue;
      image[a] = b.face.side < 0 ? -1 - image[a] : 2 * c.points[a] - 1 - image[a];
      axes |= 1u << a;
    }
    const auto found = index_of.find(key(image));
    const bool image_ok =
        found != index_of.end() && (cloud.layer[found->second] < 0 || !c.layers[cloud.layer[found->second]].symmetry);
    if (!image_ok)
      throw Error(
          fmt::format("the symmetry face '{}' mirrors a point that is not generated (a removed region "
                      "within one horizon of the face?)",
                      c.layers[layer].face.name));
    cloud.mirrors.push_back({i, found->second, axes, {}});
  }
  // Other layers: the image of each point across its own face (a body point, when the body is at
  // least a layer thick there); a corner between rollers reflects across each of them.
  cloud.face_image.assign(cloud.position.size(), -1);
  cloud.face_axes.assign(cloud.position.size(), 0u);
  for (Index i = 0; i < static_cast<Index>(cloud.position.size()); ++i) {
    const int layer = cloud.layer[i];
    if (layer < 0 || c.layers[layer].symmetry) continue;
    std::array<long, 3> image = cell_of_point[i];
    unsigned axes = 0;
    for (int a = 0; a < Dim; ++a) {
      if (image[a] >= 0 && image[a] < c.points[a]) continue;
      image[a] = image[a] < 0 ? -1 - image[a] : 2 * c.points[a] - 1 - image[a];
      axes |= 1u << a;
    }
    const auto found = index_of.find(key(image));
    if (found != index_of.end() && cloud.layer[found->second] < 0) cloud.face_image[i] = found->second;
    cloud.face_axes[i] = axes;
  }
  if (cloud.position.empty()) throw Error("the case generates no material points");
  if (cloud.position.size() > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
    throw Error(fmt::format("{} points exceed the index range", cloud.position.size()));
  return cloud;
}

template <int Dim>
std::string describe_point(const PointCloud<Dim>& cloud, Index i) {
  std::string at = "(";
  for (int a = 0; a < Dim; ++a) at += fmt::format("{}{:.6g}", a > 0 ? ", " : "", cloud.position[i][a]);
  return at + (cloud.in_body(i) ? ") in the body" : fmt::format(") in boundary layer {}", cloud.layer[i]));
}

template std::string describe_point<2>(const PointCloud<2>&, Index);
template std::string describe_point<3>(const PointCloud<3>&, Index);
template PointCloud<2> generate_points<2>(const GridSpec&);
template PointCloud<3> generate_points<3>(const GridSpec&);

}  // namespace muppm
