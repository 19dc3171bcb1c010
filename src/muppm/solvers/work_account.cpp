#include "muppm/solvers/work_account.hpp"

#include "muppm/core/deterministic_sum.hpp"
#include "muppm/loads/time_function.hpp"

namespace muppm {

template <int Dim>
void WorkAccount<Dim>::keep_previous_step(const SolidState<Dim>& s, bool with_fluid) {
  previous_velocity_ = s.velocity;
  previous_force_ = s.force;
  previous_angular_velocity_ = s.angular_velocity;
  previous_moment_ = s.moment;
  previous_external_force_ = s.external_force;
  if (with_fluid) {
    previous_pore_force_ = s.pore_force;
    previous_pore_moment_ = s.pore_moment;
  }
}

// External work: dW = sum [m (v_new - v_old) - dt/2 (f_old + f_new)] . v_half, with f the internal
// force; for a free component exactly the applied forces (traction, gravity, pore forces, damping)
// times the displacement increment, for a prescribed one the reaction's work. The load work (the
// instability guard's) takes the tractions and gravity on free components and the reactions of
// prescribed ones; the pore work the pore forces on free points.
template <int Dim>
void WorkAccount<Dim>::account(const SolidState<Dim>& s, const VelocityVerlet<Dim>& verlet, const MotionKinds& kinds,
                               const std::vector<MirrorPair>& mirrors, double plane_from, double plane_to, double dt,
                               bool with_fluid) {
  const auto& v_half = verlet.half_velocity();
  const auto& w_half = verlet.half_angular_velocity();
  const auto work = deterministic_sums<3>(
      static_cast<Index>(s.mass.size()),
      [&](Index i) {
        const Vec<Dim> impulse =
            s.mass[i] * (s.velocity[i] - previous_velocity_[i]) - 0.5 * dt * (previous_force_[i] + s.force[i]);
        const Rot<Dim> angular_impulse = s.inertia[i] * (s.angular_velocity[i] - previous_angular_velocity_[i]) -
                                         0.5 * dt * (previous_moment_[i] + s.moment[i]);
        const Vec<Dim>& v = v_half[i];
        const Vec<Dim> applied = 0.5 * dt * (previous_external_force_[i] + s.external_force[i]);
        double load = 0.0, pore = 0.0;
        for (int a = 0; a < Dim; ++a) {
          if (kinds[i][a] == 0)
            load += applied[a] * v[a];
          else if (kinds[i][a] == 1)
            load += impulse[a] * v[a];
        }
        if (with_fluid && kinds[i][0] != 2)
          pore =
              0.5 * dt *
              ((previous_pore_force_[i] + s.pore_force[i]).dot(v) + (previous_pore_moment_[i] + s.pore_moment[i]).dot(w_half[i]));
        if (kinds[i][0] == 2) return std::array<double, 3>{0.0, 0.0, 0.0};  // a mirror: the body's energy is the half's
        return std::array<double, 3>{impulse.dot(v) + angular_impulse.dot(w_half[i]), load, pore};
      },
      work_blocks_);
  // A moving mirror plane (a reflected roller) works on the body: with E the body's energy and the
  // mirror points at R u_image + 2 u_b n, dE/du_b = -sum_m f_m . n over its layer's points (f_m
  // their internal forces), so it puts in -sum_m f_m . n du_b over the step.
  double plane = 0.0;
  for (const auto& m : mirrors)
    for (int a = 0; a < Dim; ++a)
      if (m.plane[a])
        plane -= 0.5 * (previous_force_[m.point][a] + s.force[m.point][a]) *
                 (m.plane[a]->value(plane_to) - m.plane[a]->value(plane_from));
  external_work_ += work[0] + plane;
  load_work_ += work[1] + plane;
  pore_work_ += work[2];
}

template class WorkAccount<2>;
template class WorkAccount<3>;

}  // namespace muppm
