// Boundary-layer loads (formulation.md §7): prescribed displacement or velocity components of the
// layer points (essential), and tractions spread as a body force over the layer (natural); and the
// `loads` on the body points of regions (prescribed components, body forces).
#pragma once

#include <vector>

#include "muppm/discretization/point_cloud.hpp"
#include "muppm/loads/load_spec.hpp"
#include "muppm/loads/symmetry.hpp"

namespace muppm {

template <int Dim>
class BoundaryLoads {
 public:
  // `faces`: one entry per boundary layer (PointCloud::layer indexes them); `regions`: those the
  // region loads name; `layer_thickness`: rows x spacing.
  BoundaryLoads(const std::vector<BoundarySpec>& faces, const std::vector<RegionLoadSpec>& region_loads,
                const std::vector<Region>& regions, double layer_thickness, const PointCloud<Dim>& cloud);

  // Force per point from tractions at time t: traction x V_i / layer thickness, so the layer's
  // forces add up to traction x face area (the layer thickness is rows x spacing).
  void add_tractions(double t, Array<Vec<Dim>>& external_force) const;

  // Velocity over [t, t + dt] of every prescribed component, so that a displacement-prescribed
  // component lands exactly on its value at t + dt.
  void prescribe_step_velocity(double t, double dt, const Array<Vec<Dim>>& displacement, Array<Vec<Dim>>& velocity) const;
  // Velocity at time t of every prescribed component (the rate of a prescribed displacement).
  void prescribe_velocity(double t, Array<Vec<Dim>>& velocity) const;
  // Displacement of displacement-prescribed components at time t (the initial state).
  void prescribe_displacement(double t, Array<Vec<Dim>>& displacement) const;

  std::size_t prescribed_count() const { return prescribed_.size(); }
  // Calls f(point, component) for every prescribed component.
  template <typename F>
  void for_each_prescribed(F&& f) const {
    for (const auto& p : prescribed_) f(p.point, p.component);
  }
  std::size_t traction_count() const { return tractions_.size(); }

 private:
  void add_region_loads(const std::vector<RegionLoadSpec>& region_loads, const std::vector<Region>& regions,
                        const PointCloud<Dim>& cloud);
  struct Prescribed {
    Index point;
    int component;
    LoadKind kind;
    const TimeFunction* function;
  };
  struct Traction {
    Index point;
    int component;
    double scale;  // V_i / layer thickness (a traction), V_i (a body force)
    const TimeFunction* function;
  };
  std::vector<TimeFunctionPtr> owned_;
  std::vector<Prescribed> prescribed_;
  std::vector<Traction> tractions_;
};

}  // namespace muppm
