// Assembles the point data of one snapshot from the state, by the field names of the case:
// point_id first, then the fields in the case's order.
#pragma once

#include <string>
#include <vector>

#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/fluid_state.hpp"
#include "muppm/fields/solid_state.hpp"
#include "muppm/io/vtu_writer.hpp"
#include "muppm/physics/solid_model.hpp"

namespace muppm {

// The points' positions and the case's fields, in point order (a point's row is its id); with
// `points` (ascending), of those points only, in their order (a distributed run's piece).
template <int Dim>
PointData snapshot_points(const PointCloud<Dim>& cloud, const SolidState<Dim>& state, const SolidModel<Dim>& model,
                          const std::vector<std::string>& fields, const FluidState<Dim>* fluid = nullptr,
                          const std::vector<Index>* points = nullptr);

}  // namespace muppm
