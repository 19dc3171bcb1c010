// What a run with an injection measures beside the budget (docs/kgd.md, docs/hydraulic-fracture.md):
// the wellbore width and the KGD vertices of the case's rate, for series.csv and run.log.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "muppm/analysis/kgd.hpp"
#include "muppm/discretization/geometry.hpp"
#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/solid_state.hpp"

namespace muppm {

class TimeFunction;

// The injection as the monitor sees it: where, at what rate, into which crack, and the KGD
// fracture's skeleton, water and G_cr.
struct InjectionSite {
  std::array<double, 3> at{};
  const TimeFunction* rate = nullptr;  // the case's injection rate (m^2/s in 2-D), alive as long as the case
  bool one_wing = false;               // at a symmetry face: one wing of a fracture of twice the rate
  std::optional<Precrack> crack;       // the first pre-crack: the wellbore width is measured across it
  KgdInput fracture;                   // E, nu, mu, G_cr (the rate is the time function's)
};

template <int Dim>
class InjectionMonitor {
 public:
  InjectionMonitor(const InjectionSite& site, const PointCloud<Dim>& cloud);

  // An injection point on a symmetry face feeds one wing of a fracture of twice the rate.
  bool one_wing() const { return site_.one_wing; }
  // The KGD fracture of this injection: the case's skeleton, water and G_cr, the rate at t.
  KgdInput kgd_input(double t) const;
  // The vertices at t (kgd_toughness_vertex, kgd_viscosity_vertex), NaN before there is a rate.
  KgdFracture toughness_vertex(double t) const { return vertex(kgd_toughness_vertex, t); }
  KgdFracture viscosity_vertex(double t) const { return vertex(kgd_viscosity_vertex, t); }
  // The jump of the normal displacement between the body points nearest the injection point on
  // either side of the first pre-crack (2-D; NaN without a pre-crack or in 3-D).
  double wellbore_width(const SolidState<Dim>& s) const;
  // run.log's line on the injection and the KGD regime at t = 0.
  std::string describe(std::size_t injection_points) const;

 private:
  KgdFracture vertex(KgdFracture (*solution)(const KgdInput&, double), double t) const;
  InjectionSite site_;
  Index faces_[2] = {-1, -1};  // above and below the pre-crack at the injection point
  double normal_[2] = {0.0, 0.0};
};

}  // namespace muppm
