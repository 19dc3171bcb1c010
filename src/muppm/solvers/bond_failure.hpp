// The bonds' failure (formulation.md §6) as a module of the simulation: the pre-cracks at the
// start, a step's breakage by the energy criterion (44)-(45), the damage (47) it leaves, and its
// running counts (bonds broken, energy released). Which points may fail is the setup's.
#pragma once

#include <vector>

#include "muppm/discretization/geometry.hpp"
#include "muppm/kernels/fracture_kernels.hpp"
#include "muppm/kernels/solid_kernels.hpp"
#include "muppm/parallel/point_exchange.hpp"

namespace muppm {

template <int Dim>
class BondFailure {
 public:
  BondFailure() = default;  // no failure: nothing breaks
  BondFailure(const FractureParams& params, std::vector<Precrack> precracks)
      : enabled_(true), params_(params), precracks_(std::move(precracks)) {}

  bool enabled() const { return enabled_; }
  const FractureParams& params() const { return params_; }
  // Cuts the pre-cracks and counts the bonds they broke; then, once the skeleton's shape tensors
  // follow, bonds_broken(all) sets the damage.
  void start(const PointCloud<Dim>& cloud, const Family& family, BondState& bonds, SolidState<Dim>& s,
             const PointExchange* exchange = nullptr);
  // Breaks the bonds whose work reached W_cr; the points that lost bonds (empty: none broke).
  // Distributed (`exchange`): each process holds its own bonds' work only (the force pass's); the
  // processes look for critical points among their own, and only a step that has one anywhere
  // shares the work and the flags before the pairs break (on every process alike). With its own
  // families only, a process breaks its own points' bonds after the ghosts' work and flags came,
  // and the processes' broken points are gathered: the list is the whole body's.
  const std::vector<Index>& advance(const PointCloud<Dim>& cloud, const Family& family, BondState& bonds,
                                    const SolidState<Dim>& s, const PointExchange* exchange = nullptr);
  // The damage (47) of the listed points (null: every point), after their shape tensors.
  void bonds_broken(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, const std::vector<Index>* points) const {
    update_damage(mesh, s, params_, points);
  }
  // The points the last advance broke bonds of.
  const std::vector<Index>& last_broken() const { return breakage_.points; }
  long broken_bonds() const { return broken_bonds_; }
  double dissipated() const { return dissipated_; }  // sum over broken pairs of W_ij V_i V_j

  template <class Archive>
  void checkpoint(Archive& ar) {
    ar("dissipated", dissipated_), ar("broken_bonds", broken_bonds_), ar("breakage_points", breakage_.points);
  }

 private:
  bool enabled_ = false;
  FractureParams params_;
  std::vector<Precrack> precracks_;
  Breakage breakage_;  // reused every step
  long broken_bonds_ = 0;
  double dissipated_ = 0.0;
};

}  // namespace muppm
