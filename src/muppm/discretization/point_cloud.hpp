// Material points on a uniform grid: the body, minus removed regions, plus a boundary layer of
// ceil(horizon/spacing) rows outside each face that carries a load (formulation.md §7).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "muppm/core/types.hpp"
#include "muppm/discretization/geometry.hpp"

namespace muppm {

class TimeFunction;

// A face that carries a boundary layer, as the point generator needs it.
struct LayerFace {
  Face face;
  bool symmetry = false;  // a symmetry layer: the mirror image of the body across the face
  bool roller = false;    // a reflected roller (a moving mirror): corners between rollers are generated
  // The part of the face the layer covers: a layer point is generated where its foot on the face
  // lies in the region (none: the whole face). Entries of one face with regions share it.
  std::optional<Region> region;
};

// What the points are generated from (the case's domain, regions and boundaries, Case::grid()).
struct GridSpec {
  double spacing = 0.0;
  std::array<long, 3> points{1, 1, 1};  // grid cells along each axis
  Box box;
  double thickness = 1.0;         // 2-D
  long layer_rows = 0;            // rows of each boundary layer
  std::vector<Region> removed;    // regions without body points (shapes, not point lists)
  std::vector<LayerFace> layers;  // one per boundary entry, in the case's order
};

// A point of a symmetry layer and its mirror image in the body (formulation.md §7).
struct MirrorPair {
  Index point;    // the layer point
  Index image;    // the point reflected across the face(s): a body point or another layer's
  unsigned axes;  // bit a set: reflected across the face normal to axis a
  // A reflected roller's (formulation.md §7): per axis, the plane's normal displacement u_b(t),
  // so that the layer's u = R u_image + 2 u_b n (two at a corner between rollers); null: fixed.
  std::array<const TimeFunction*, 3> plane{};
};

template <int Dim>
struct PointCloud {
  Array<Vec<Dim>> position;    // reference positions X
  std::vector<double> volume;  // V (2-D: spacing^2 * thickness)
  // -1 for body points; otherwise the index into GridSpec::layers (the case's boundaries) of the
  // layer the point belongs to.
  std::vector<int> layer;
  double spacing = 0.0;
  double thickness = 1.0;           // 2-D out-of-plane thickness (1 in 3-D)
  std::vector<MirrorPair> mirrors;  // the points of symmetry layers, each with its image
  // A point of another face's layer: the body point it reflects across that face (its face's
  // axis is the reflected one), -1 where there is none (body points, symmetry layers, or a body
  // thinner than the layer); the reflected faces of formulation.md §7.
  std::vector<Index> face_image;
  std::vector<unsigned> face_axes;  // the axes it is reflected across (its face's; a roller corner's two)

  Index size() const { return static_cast<Index>(position.size()); }
  bool in_body(Index i) const { return layer[i] < 0; }
};

template <int Dim>
PointCloud<Dim> generate_points(const GridSpec& c);

// Whether point i lies in `region` (null: every point), within 1e-12 m of its surface.
template <int Dim>
bool in_region(const Region* region, const PointCloud<Dim>& cloud, Index i) {
  return !region || region->contains(cloud.position[i].data(), i, Dim, 1e-12);
}

// Where point i lies, for messages: "(x, y) in the body" or "(x, y) in boundary layer k".
template <int Dim>
std::string describe_point(const PointCloud<Dim>& cloud, Index i);

}  // namespace muppm
