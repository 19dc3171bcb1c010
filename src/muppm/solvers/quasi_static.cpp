#include "muppm/solvers/quasi_static.hpp"

namespace muppm {

template <int Dim>
double QuasiStatic<Dim>::scale_masses(double step, double limit, double safety, double factor, double damping,
                                      SolidState<Dim>& s) {
  mass_scale_ = factor > 0.0 ? factor : std::max(1.0, std::pow(step / (safety * limit), 2));
  for (std::size_t i = 0; i < s.mass.size(); ++i) {
    s.mass[i] *= mass_scale_;
    s.inertia[i] *= mass_scale_;
  }
  damping_ = damping >= 0.0 ? damping : 0.0;
  return limit * std::sqrt(mass_scale_);
}

template <int Dim>
void QuasiStatic<Dim>::update_adaptive_damping(const PointCloud<Dim>& cloud, const SolidState<Dim>& s,
                                               const Array<Vec<Dim>>& half_velocity, double dt) {
  double num = 0.0, den = 0.0;
  for (Index i = 0; i < cloud.size(); ++i) {
    if (!cloud.in_body(i)) continue;
    for (int a = 0; a < Dim; ++a) {
      const double u = s.displacement[i][a], v = half_velocity[i][a];
      den += u * u;
      if (v != 0.0) num += u * u * (-(s.acceleration[i][a] - previous_acceleration_[i][a]) / (dt * v));
    }
  }
  damping_ = (num > 0.0 && den > 0.0) ? std::min(2.0 * std::sqrt(num / den), 2.0 / dt) : 0.0;
  previous_acceleration_ = s.acceleration;
}

template class QuasiStatic<2>;
template class QuasiStatic<3>;

}  // namespace muppm
