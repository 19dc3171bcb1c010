// Symmetry layers (formulation.md §7): every point of the layer is the mirror image of a point of
// the body (or, at a corner, of another face's layer) reflected across the symmetry face(s). It
// takes the image's motion and, so that the body sees exactly the mirrored body (and the forces
// stay the gradient of one energy), the image's per-point states too, reflected by R = diag(s),
// s_a = -1 on each reflected axis: a vector becomes R v, a tensor R A R, a rotation (a pseudo-
// vector) det(R) R theta, a wryness or couple stress det(R) R A R (2-D: the rotation is theta_z,
// which only takes det(R)).
#pragma once

#include <vector>

#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/solid_state.hpp"

namespace muppm {

template <int Dim>
Vec<Dim> reflection_signs(unsigned axes) {
  Vec<Dim> s;
  for (int a = 0; a < Dim; ++a) s[a] = (axes >> a) & 1u ? -1.0 : 1.0;
  return s;
}

inline double reflection_determinant(unsigned axes) {
  double d = 1.0;
  for (int a = 0; a < 3; ++a) d *= (axes >> a) & 1u ? -1.0 : 1.0;
  return d;
}

template <int Dim>
Vec<Dim> reflect(const Vec<Dim>& v, unsigned axes) {
  return v.cwiseProduct(reflection_signs<Dim>(axes));
}

template <int Dim>
Mat<Dim> reflect(const Mat<Dim>& a, unsigned axes) {  // R A R
  const Vec<Dim> s = reflection_signs<Dim>(axes);
  return s.asDiagonal() * a * s.asDiagonal();
}

template <int Dim>
Rot<Dim> reflect_rotation(const Rot<Dim>& t, unsigned axes) {
  const double det = reflection_determinant(axes);
  if constexpr (Dim == 3)
    return det * reflect<3>(t, axes);
  else
    return det * t;
}

template <int Dim>
RotMat<Dim> reflect_rotation(const RotMat<Dim>& a, unsigned axes) {
  const double det = reflection_determinant(axes);
  const Vec<Dim> s = reflection_signs<Dim>(axes);
  if constexpr (Dim == 3)
    return det * (s.asDiagonal() * a * s.asDiagonal());
  else
    return det * (a * s.asDiagonal());
}

// The layer points' displacement-like vector and rotation from their images, in order (a corner
// mirrors another layer's point after it). A moving mirror (a reflected roller, formulation.md §7)
// adds twice its plane's motion along the plane's normal: `offset(plane)` is that motion (u_b(t),
// its rate, or its increment over a step divided by the step).
template <int Dim, typename Offset>
void mirror_layers(const std::vector<MirrorPair>& mirrors, Array<Vec<Dim>>& vector, Array<Rot<Dim>>& rotation, Offset&& offset) {
  for (const auto& m : mirrors) {
    vector[m.point] = reflect<Dim>(vector[m.image], m.axes);
    for (int a = 0; a < Dim; ++a)
      if (m.plane[a]) vector[m.point][a] += 2.0 * offset(*m.plane[a]);
    rotation[m.point] = reflect_rotation<Dim>(rotation[m.image], m.axes);
  }
}

template <int Dim>
void mirror_layers(const std::vector<MirrorPair>& mirrors, Array<Vec<Dim>>& vector, Array<Rot<Dim>>& rotation) {
  mirror_layers<Dim>(mirrors, vector, rotation, [](const TimeFunction&) { return 0.0; });
}

// The per-point states the force pass reads at a neighbour: strain, wryness, the stress factors
// of (29)-(30) and the conditioning flag (after compute_stresses, before the forces).
template <int Dim>
void mirror_solid_state(const std::vector<MirrorPair>& mirrors, SolidState<Dim>& s) {
  for (const auto& m : mirrors) {
    const Index l = m.point, i = m.image;
    s.shape_ok[l] = s.shape_ok[i];
    s.shape_inv[l] = reflect<Dim>(s.shape_inv[i], m.axes);
    s.strain[l] = reflect<Dim>(s.strain[i], m.axes);
    s.stress[l] = reflect<Dim>(s.stress[i], m.axes);
    s.stress_shape[l] = reflect<Dim>(s.stress_shape[i], m.axes);
    s.stab_stress[l] = reflect<Dim>(s.stab_stress[i], m.axes);
    s.wryness[l] = reflect_rotation<Dim>(s.wryness[i], m.axes);
    s.couple_stress[l] = reflect_rotation<Dim>(s.couple_stress[i], m.axes);
    s.couple_shape[l] = reflect_rotation<Dim>(s.couple_shape[i], m.axes);
    s.stab_couple[l] = reflect_rotation<Dim>(s.stab_couple[i], m.axes);
  }
}

}  // namespace muppm
