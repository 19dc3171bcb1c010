#include "muppm/loads/boundary_loads.hpp"

namespace muppm {

template <int Dim>
BoundaryLoads<Dim>::BoundaryLoads(const std::vector<BoundarySpec>& faces, const std::vector<RegionLoadSpec>& region_loads,
                                  const std::vector<Region>& regions, double layer_thickness, const PointCloud<Dim>& cloud) {
  for (const auto& b : faces)
    for (const auto& load : b.loads) owned_.push_back(load.function);
  for (Index i = 0; i < cloud.size(); ++i) {
    const int layer = cloud.layer[i];
    if (layer < 0 || faces[layer].reflects_displacement()) continue;  // a moving mirror (symmetry.hpp)
    for (const auto& load : faces[layer].loads) {
      if (load.kind == LoadKind::traction)
        tractions_.push_back({i, load.component, cloud.volume[i] / layer_thickness, load.function.get()});
      else
        prescribed_.push_back({i, load.component, load.kind, load.function.get()});
    }
  }
  add_region_loads(region_loads, regions, cloud);
}

// The `loads` entries act on the body points of their regions (the layers are the faces'). A body
// force b (N/m^3) is the force b V_i on each point.
template <int Dim>
void BoundaryLoads<Dim>::add_region_loads(const std::vector<RegionLoadSpec>& region_loads, const std::vector<Region>& regions,
                                          const PointCloud<Dim>& cloud) {
  for (const auto& l : region_loads) {
    const Region* region = region_or_all(regions, l.region);
    for (const auto& load : l.loads) owned_.push_back(load.function);
    for (Index i = 0; i < cloud.size(); ++i) {
      if (!cloud.in_body(i) || !in_region(region, cloud, i)) continue;
      for (const auto& load : l.loads) {
        if (load.kind == LoadKind::body_force)
          tractions_.push_back({i, load.component, cloud.volume[i], load.function.get()});
        else
          prescribed_.push_back({i, load.component, load.kind, load.function.get()});
      }
    }
  }
}

template <int Dim>
void BoundaryLoads<Dim>::add_tractions(double t, Array<Vec<Dim>>& external_force) const {
  for (const auto& tr : tractions_) external_force[tr.point][tr.component] += tr.scale * tr.function->value(t);
}

template <int Dim>
void BoundaryLoads<Dim>::prescribe_step_velocity(double t, double dt, const Array<Vec<Dim>>& displacement,
                                                 Array<Vec<Dim>>& velocity) const {
  for (const auto& p : prescribed_) {
    double& v = velocity[p.point][p.component];
    if (p.kind == LoadKind::velocity)
      v = p.function->value(t + 0.5 * dt);
    else
      v = (p.function->value(t + dt) - displacement[p.point][p.component]) / dt;
  }
}

template <int Dim>
void BoundaryLoads<Dim>::prescribe_velocity(double t, Array<Vec<Dim>>& velocity) const {
  for (const auto& p : prescribed_)
    velocity[p.point][p.component] = p.kind == LoadKind::velocity ? p.function->value(t) : p.function->rate(t);
}

template <int Dim>
void BoundaryLoads<Dim>::prescribe_displacement(double t, Array<Vec<Dim>>& displacement) const {
  for (const auto& p : prescribed_)
    if (p.kind == LoadKind::displacement) displacement[p.point][p.component] = p.function->value(t);
}

template class BoundaryLoads<2>;
template class BoundaryLoads<3>;

}  // namespace muppm
