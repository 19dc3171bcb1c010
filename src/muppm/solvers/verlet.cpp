#include "muppm/solvers/verlet.hpp"

namespace muppm {

template <int Dim>
void VelocityVerlet<Dim>::first_kick(SolidState<Dim>& s, double dt, double c) const {
  const Index n = static_cast<Index>(s.velocity.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    s.velocity[i] += 0.5 * dt * (s.acceleration[i] - c * s.velocity[i]);
    s.angular_velocity[i] += 0.5 * dt * (s.angular_acceleration[i] - c * s.angular_velocity[i]);
  }
}

template <int Dim>
void VelocityVerlet<Dim>::drift(SolidState<Dim>& s, double dt) const {
  const Index n = static_cast<Index>(s.velocity.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    s.displacement[i] += dt * s.velocity[i];
    s.micro_rotation[i] += dt * s.angular_velocity[i];
  }
}

template <int Dim>
void VelocityVerlet<Dim>::second_kick(SolidState<Dim>& s, double dt, double c) const {
  const Index n = static_cast<Index>(s.velocity.size());
  const double damped = 1.0 / (1.0 + 0.5 * c * dt);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    s.velocity[i] = damped * (half_velocity_[i] + 0.5 * dt * s.acceleration[i]);
    s.angular_velocity[i] = damped * (half_angular_velocity_[i] + 0.5 * dt * s.angular_acceleration[i]);
  }
}

template class VelocityVerlet<2>;
template class VelocityVerlet<3>;

}  // namespace muppm
