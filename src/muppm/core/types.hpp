// Dimension traits and small fixed-size tensors shared by every module.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace muppm {

using Index = std::int32_t;

// Dim = 2 (plane strain, rotation about the out-of-plane axis) or 3.
template <int Dim>
struct DimTraits {
  static_assert(Dim == 2 || Dim == 3, "muppm supports Dim = 2 or 3");
  static constexpr int rot = (Dim == 2) ? 1 : 3;  // components of a micro-rotation
};

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;
template <int Dim>
using Mat = Eigen::Matrix<double, Dim, Dim>;
template <int Dim>
using Rot = Eigen::Matrix<double, DimTraits<Dim>::rot, 1>;
// Wryness and couple stress: rotation components x space directions (2-D: 1 x 2).
template <int Dim>
using RotMat = Eigen::Matrix<double, DimTraits<Dim>::rot, Dim>;

template <class T>
using Array = std::vector<T, Eigen::aligned_allocator<T>>;

// An allocator whose new elements are left uninitialised: for a buffer each of whose rows is
// written before it is read, so that the rows a process never fills are never touched and the
// system never maps their pages (a distributed run fills its points' and ghosts' rows only).
template <class T>
struct UninitialisedAllocator : std::allocator<T> {
  using value_type = T;
  UninitialisedAllocator() = default;
  template <class U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
// The passes' neighbour records (kernels/point_lanes.hpp).
using RecordBuffer = std::vector<double, UninitialisedAllocator<double>>;

// theta x xi. 2-D: theta is the out-of-plane component, theta x xi = theta (-xi_y, xi_x)
// (formulation.md §1).
inline Vec<2> cross(const Rot<2>& t, const Vec<2>& x) { return Vec<2>(-t[0] * x[1], t[0] * x[0]); }
inline Vec<3> cross(const Rot<3>& t, const Vec<3>& x) { return t.cross(x); }

// a x b of two in-plane vectors: 2-D gives the scalar out-of-plane component.
inline Rot<2> cross(const Vec<2>& a, const Vec<2>& b) { return Rot<2>(a[0] * b[1] - a[1] * b[0]); }

// The skew matrix W(theta) with W xi = theta x xi.
inline Mat<2> skew(const Rot<2>& t) {
  Mat<2> w;
  w << 0.0, -t[0], t[0], 0.0;
  return w;
}
inline Mat<3> skew(const Rot<3>& t) {
  Mat<3> w;
  w << 0.0, -t[2], t[1], t[2], 0.0, -t[0], -t[1], t[0], 0.0;
  return w;
}

// Axial vector of the antisymmetric part of a tensor, "e_kab s_ba" (the moment of a stress).
inline Rot<2> axial_moment(const Mat<2>& s) { return Rot<2>(s(1, 0) - s(0, 1)); }
inline Rot<3> axial_moment(const Mat<3>& s) { return Rot<3>(s(2, 1) - s(1, 2), s(0, 2) - s(2, 0), s(1, 0) - s(0, 1)); }

}  // namespace muppm
