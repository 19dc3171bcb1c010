#include "muppm/analysis/injection_monitor.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "muppm/loads/time_function.hpp"

namespace muppm {

template <int Dim>
InjectionMonitor<Dim>::InjectionMonitor(const InjectionSite& site, const PointCloud<Dim>& cloud) : site_(site) {
  if (Dim != 2 || !site.crack) return;
  const Precrack& crack = *site.crack;
  const double length = std::hypot(crack.edge_a[0], crack.edge_a[1]);
  if (!(length > 0.0)) return;
  normal_[0] = -crack.edge_a[1] / length;
  normal_[1] = crack.edge_a[0] / length;
  const auto& at = site.at;
  double best[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (Index i = 0; i < cloud.size(); ++i) {
    if (!cloud.in_body(i)) continue;
    const double dx = cloud.position[i][0] - at[0], dy = cloud.position[i][1] - at[1];
    const double side = dx * normal_[0] + dy * normal_[1], d2 = dx * dx + dy * dy;
    if (side == 0.0) continue;
    const int k = side > 0.0 ? 0 : 1;
    if (d2 < best[k]) best[k] = d2, faces_[k] = i;
  }
}

template <int Dim>
double InjectionMonitor<Dim>::wellbore_width(const SolidState<Dim>& s) const {
  if (faces_[0] < 0 || faces_[1] < 0) return std::numeric_limits<double>::quiet_NaN();
  const auto jump = s.displacement[faces_[0]] - s.displacement[faces_[1]];
  return jump[0] * normal_[0] + jump[1] * normal_[1];
}

template <int Dim>
KgdInput InjectionMonitor<Dim>::kgd_input(double t) const {
  KgdInput in = site_.fracture;
  in.total_rate = (site_.one_wing ? 2.0 : 1.0) * site_.rate->value(t);
  return in;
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
  std::string kgd = "no KGD comparison at t = 0 (zero rate)";
  if (in.total_rate > 0.0) {
    const KgdScales sc = kgd_scales(in);
    kgd = fmt::format("KGD at t = 0: Q0 {:.6g} m^2/s, E' {:.6g} Pa, K_Ic {:.6g} Pa m^1/2, dimensionless toughness {:.4g} ({})",
                      in.total_rate, sc.plane_strain_modulus, sc.toughness, kgd_dimensionless_toughness(in), kgd_regime(in));
  }
  return fmt::format("injection into {} points ({}: the KGD columns are for {}); {}", injection_points,
                     site_.one_wing ? "one wing at a symmetry face" : "the whole fracture",
                     site_.one_wing ? "twice the rate" : "the rate", kgd);
}

template class InjectionMonitor<2>;
template class InjectionMonitor<3>;

}  // namespace muppm
