// The quasi-static mode of the solid (time.quasi_static, formulation.md §8): fictitious masses
// m' = s m, I' = s I that make the given step stable, viscous damping (given, or Kilic & Madenci's
// adaptive one), and the count of relaxation pseudo-steps after breakage.
#pragma once

#include <algorithm>
#include <cmath>

#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/solid_state.hpp"

namespace muppm {

template <int Dim>
class QuasiStatic {
 public:
  // At most this many relaxation pseudo-steps after one step.
  static constexpr int max_relaxation = 200;

  // Masses scaled so that `step` is `safety` of the stable one (the limit scales as the square
  // root of the mass), or by `factor` when it is > 0 (which must make it stable); damping c >= 0
  // as given, < 0 adaptive. Returns the stable limit with the scaled masses.
  double scale_masses(double step, double stable_limit, double safety, double factor, double damping, SolidState<Dim>& s);
  // After the first accelerations with the scaled masses: the adaptive damping's first reference.
  void start(const SolidState<Dim>& s) { previous_acceleration_ = s.acceleration; }
  // c = 2 (u.K u / u.u)^1/2 with the diagonal stiffness K_aa = -(a_new - a_old)_a / (dt v_half_a)
  // of each body point's components: the damping of the mode the body moves in now, critical for it.
  void update_adaptive_damping(const PointCloud<Dim>& cloud, const SolidState<Dim>& s, const Array<Vec<Dim>>& half_velocity,
                               double dt);
  // A step's relaxation: `pseudo_steps` of it, `still_breaking` when the last one broke bonds.
  void count_relaxation(int pseudo_steps, bool still_breaking) {
    relaxation_steps_ += pseudo_steps;
    max_relaxation_in_step_ = std::max(max_relaxation_in_step_, pseudo_steps);
    if (still_breaking) ++relaxation_capped_;
  }

  double mass_scale() const { return mass_scale_; }
  double damping() const { return damping_; }
  long relaxation_steps() const { return relaxation_steps_; }
  int max_relaxation_in_step() const { return max_relaxation_in_step_; }
  long relaxation_capped() const { return relaxation_capped_; }

  template <class Archive>
  void checkpoint(Archive& ar) {
    ar("mass_scale", mass_scale_), ar("damping", damping_), ar("previous_acceleration", previous_acceleration_);
    ar("relaxation_steps", relaxation_steps_), ar("relaxation_capped", relaxation_capped_);
    ar("max_relaxation_in_step", max_relaxation_in_step_);
  }

 private:
  double mass_scale_ = 1.0;                // 1: the real masses (a dynamic run)
  double damping_ = 0.0;                   // c (1/s): a = F/m' - c v
  Array<Vec<Dim>> previous_acceleration_;  // adaptive damping: the last step's accelerations
  long relaxation_steps_ = 0, relaxation_capped_ = 0;
  int max_relaxation_in_step_ = 0;
};

}  // namespace muppm
