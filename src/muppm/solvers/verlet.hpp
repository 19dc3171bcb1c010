// Velocity Verlet (central differences) for displacement and micro-rotation (formulation.md §8),
// with a viscous damping c taken implicitly in the second kick, so that any c is stable:
// v_half = v + dt/2 (a - c v), u += dt v_half, v = (v_half + dt/2 a) / (1 + c dt/2).
// What holds some components to prescribed values (loads, mirrors) is the caller's, between the
// first kick and keep_half_step.
#pragma once

#include "muppm/fields/solid_state.hpp"

namespace muppm {

template <int Dim>
class VelocityVerlet {
 public:
  void first_kick(SolidState<Dim>& s, double dt, double damping) const;
  // The half-step velocities as set (after the prescribed and mirrored components).
  void keep_half_step(const SolidState<Dim>& s) {
    half_velocity_ = s.velocity;
    half_angular_velocity_ = s.angular_velocity;
  }
  void drift(SolidState<Dim>& s, double dt) const;
  void second_kick(SolidState<Dim>& s, double dt, double damping) const;
  const Array<Vec<Dim>>& half_velocity() const { return half_velocity_; }
  const Array<Rot<Dim>>& half_angular_velocity() const { return half_angular_velocity_; }

 private:
  Array<Vec<Dim>> half_velocity_;
  Array<Rot<Dim>> half_angular_velocity_;
};

}  // namespace muppm
