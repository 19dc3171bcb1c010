#include "muppm/analysis/injection_monitor.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace muppm {

namespace {

bool at_symmetry_face(const Case& c) {
  for (const auto& b : c.boundaries) {
    if (!b.symmetry) continue;
    const double face = b.face.side < 0 ? c.box.min[b.face.axis] : c.box.max[b.face.axis];
    if (std::abs(c.injection->at[b.face.axis] - face) < 1e-9 * (1.0 + std::abs(face))) return true;
  }
  return false;
}

}  // namespace

template <int Dim>
InjectionMonitor<Dim>::InjectionMonitor(const Case& c, const PointCloud<Dim>& cloud) : case_(c), one_wing_(at_symmetry_face(c)) {
  if (Dim != 2 || c.fracture.precracks.empty()) return;
  const Precrack& crack = c.fracture.precracks.front();
  const double length = std::hypot(crack.edge_a[0], crack.edge_a[1]);
  if (!(length > 0.0)) return;
  normal_[0] = -crack.edge_a[1] / length;
  normal_[1] = crack.edge_a[0] / length;
  const auto& at = c.injection->at;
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
  KgdInput in;
  in.youngs_modulus = case_.material.youngs();
  in.poissons_ratio = case_.material.poisson();
  in.viscosity = case_.fluid.water.viscosity;
  in.fracture_energy = case_.fracture.energy_release_rate;
  in.total_rate = (one_wing_ ? 2.0 : 1.0) * case_.injection->rate->value(t);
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
                     one_wing_ ? "one wing at a symmetry face" : "the whole fracture", one_wing_ ? "twice the rate" : "the rate",
                     kgd);
}

template class InjectionMonitor<2>;
template class InjectionMonitor<3>;

}  // namespace muppm
