// The work the forces do on the skeleton over a step (formulation.md §8: the energy balance and
// the instability guard): each force's impulse over the two half-kicks times the half-step
// velocity. It keeps the start of the step and the running integrals.
#pragma once

#include <array>
#include <vector>

#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/solid_state.hpp"
#include "muppm/solvers/verlet.hpp"

namespace muppm {

template <int Dim>
class WorkAccount {
 public:
  // Per point and component: 0 moves freely, 1 prescribed by a load, 2 mirrored (symmetry layer,
  // reflected roller, a traction-free layer's point).
  using MotionKinds = std::vector<std::array<unsigned char, Dim>>;

  // The state the step starts from (copies into kept storage); the pore forces with pore water.
  void keep_previous_step(const SolidState<Dim>& s, bool with_fluid);
  // The step's work at its end. `mirrors`' moving planes move from plane_from to plane_to.
  void account(const SolidState<Dim>& s, const VelocityVerlet<Dim>& verlet, const MotionKinds& kinds,
               const std::vector<MirrorPair>& mirrors, double plane_from, double plane_to, double dt, bool with_fluid);

  double external_work() const { return external_work_; }  // loads, reactions, gravity, pore forces, damping
  double load_work() const { return load_work_; }          // tractions and gravity on free components, reactions
  double pore_work() const { return pore_work_; }          // the pore forces on free points

  template <class Archive>
  void checkpoint(Archive& ar) {
    ar("external_work", external_work_), ar("pore_work", pore_work_), ar("load_work", load_work_);
    ar("previous_velocity", previous_velocity_), ar("previous_force", previous_force_);
    ar("previous_pore_force", previous_pore_force_), ar("previous_external_force", previous_external_force_);
    ar("previous_angular_velocity", previous_angular_velocity_), ar("previous_moment", previous_moment_);
    ar("previous_pore_moment", previous_pore_moment_);
  }

 private:
  double external_work_ = 0.0, load_work_ = 0.0, pore_work_ = 0.0;
  // The previous step's, kept to account the work without allocating.
  Array<Vec<Dim>> previous_velocity_, previous_force_, previous_pore_force_, previous_external_force_;
  Array<Rot<Dim>> previous_angular_velocity_, previous_moment_, previous_pore_moment_;
  std::vector<std::array<double, 3>> work_blocks_;
};

}  // namespace muppm
