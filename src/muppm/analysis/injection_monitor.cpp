#include "muppm/analysis/injection_monitor.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "muppm/loads/time_function.hpp"

namespace muppm {

namespace {

// The unit normal of a pre-crack's line (2-D) or plane (3-D); zero for a degenerate one.
template <int Dim>
Vec<Dim> crack_normal(const Precrack& c) {
  Vec<Dim> n = Vec<Dim>::Zero();
  if constexpr (Dim == 2) {
    n << -c.edge_a[1], c.edge_a[0];
  } else if (c.disk()) {
    n << c.normal[0], c.normal[1], c.normal[2];
  } else {
    n = Vec<3>(c.edge_a[0], c.edge_a[1], c.edge_a[2]).cross(Vec<3>(c.edge_b[0], c.edge_b[1], c.edge_b[2]));
  }
  const double length = n.norm();
  return length > 0.0 ? Vec<Dim>(n / length) : Vec<Dim>::Zero();
}

}  // namespace

template <int Dim>
InjectionMonitor<Dim>::InjectionMonitor(const InjectionSite& site, const PointCloud<Dim>& cloud) : site_(site) {
  if (!site.crack) return;
  normal_ = crack_normal<Dim>(*site.crack);
  if (normal_.squaredNorm() == 0.0) return;
  Vec<Dim> at;
  for (int a = 0; a < Dim; ++a) at[a] = site.at[a];
  double best[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (Index i = 0; i < cloud.size(); ++i) {
    if (!cloud.in_body(i)) continue;
    const Vec<Dim> d = cloud.position[i] - at;
    const double side = d.dot(normal_), d2 = d.squaredNorm();
    if (side == 0.0) continue;
    const int k = side > 0.0 ? 0 : 1;
    if (d2 < best[k]) best[k] = d2, faces_[k] = i;
    const double spacing = std::cbrt(cloud.volume[i]);
    if (Dim == 3 && side > 0.0 && side <= (1.0 + 1e-6) * spacing) row_.push_back(i), row_area_.push_back(spacing * spacing);
  }
}

template <int Dim>
bool InjectionMonitor<Dim>::plane_mirrored() const {
  for (int a = 0; a < Dim; ++a)
    if (site_.mirrored[a] && std::abs(std::abs(normal_[a]) - 1.0) < 1e-12) return true;
  return false;
}

template <int Dim>
int InjectionMonitor<Dim>::copies() const {
  int n = 1;
  for (int a = 0; a < Dim; ++a) n *= site_.mirrored[a] ? 2 : 1;
  return n;
}

template <int Dim>
double InjectionMonitor<Dim>::wellbore_width(const SolidState<Dim>& s) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (faces_[0] < 0) return nan;
  if (plane_mirrored()) return 2.0 * s.displacement[faces_[0]].dot(normal_);  // the image moves the other way
  if (faces_[1] < 0) return nan;
  return (s.displacement[faces_[0]] - s.displacement[faces_[1]]).dot(normal_);
}

template <int Dim>
double InjectionMonitor<Dim>::crack_radius(const SolidState<Dim>& s) const {
  if (Dim != 3 || row_.empty()) return std::numeric_limits<double>::quiet_NaN();
  double area = 0.0;
  for (std::size_t k = 0; k < row_.size(); ++k)
    if (s.fractured[row_[k]]) area += row_area_[k];
  const int in_plane = copies() / (plane_mirrored() ? 2 : 1);
  return std::sqrt(in_plane * area / std::numbers::pi);
}

template <int Dim>
KgdInput InjectionMonitor<Dim>::kgd_input(double t) const {
  KgdInput in = site_.fracture;
  in.total_rate = copies() * site_.rate->value(t);
  return in;
}

template <int Dim>
RadialFracture InjectionMonitor<Dim>::radial_vertex(double t) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const KgdInput in = kgd_input(t);
  return t > 0.0 && in.total_rate > 0.0 ? radial_toughness_vertex(in, t) : RadialFracture{nan, nan, nan};
}

template <int Dim>
double InjectionMonitor<Dim>::radial_toughness(double t) const {
  const KgdInput in = kgd_input(t);
  return t > 0.0 && in.total_rate > 0.0 ? radial_dimensionless_toughness(in, t) : std::numeric_limits<double>::quiet_NaN();
}

template <int Dim>
KgdFracture InjectionMonitor<Dim>::vertex(KgdFracture (*solution)(const KgdInput&, double), double t) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const KgdInput in = kgd_input(t);
  return t > 0.0 && in.total_rate > 0.0 ? solution(in, t) : KgdFracture{nan, nan, nan};
}

template <int Dim>
std::string InjectionMonitor<Dim>::describe(std::size_t injection_points) const {
  const KgdInput in = kgd_input(0.0);
  const int n = copies();
  const std::string part = n == 1 ? "the whole fracture" : fmt::format("1/{} of the fracture at its symmetry faces", n);
  const std::string columns = n == 1 ? "the rate" : fmt::format("{} x the rate", n);
  std::string vertex = "no vertex comparison at t = 0 (zero rate)";
  if (in.total_rate > 0.0) {
    const KgdScales sc = kgd_scales(in);
    vertex = Dim == 2
                 ? fmt::format(
                       "KGD at t = 0: Q0 {:.6g} m^2/s, E' {:.6g} Pa, K_Ic {:.6g} Pa m^1/2, dimensionless toughness {:.4g} ({})",
                       in.total_rate, sc.plane_strain_modulus, sc.toughness, kgd_dimensionless_toughness(in), kgd_regime(in))
                 : fmt::format(
                       "radial fracture at t = 0: Q0 {:.6g} m^3/s, E' {:.6g} Pa, K_Ic {:.6g} Pa m^1/2 (the dimensionless "
                       "toughness K_m grows as t^1/9: series.csv's radial_toughness; K vertex for K_m > 3.5)",
                       in.total_rate, sc.plane_strain_modulus, sc.toughness);
  }
  return fmt::format("injection into {} points ({}: the vertex columns are for {}); {}", injection_points, part, columns, vertex);
}

template class InjectionMonitor<2>;
template class InjectionMonitor<3>;

}  // namespace muppm
