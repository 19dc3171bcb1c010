// What a run with an injection measures beside the budget (docs/kgd.md, docs/hydraulic-fracture.md):
// the wellbore width and the KGD vertices of the case's rate, for series.csv and run.log.
#pragma once

#include <string>

#include "muppm/analysis/kgd.hpp"
#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/solid_state.hpp"
#include "muppm/io/case.hpp"

namespace muppm {

template <int Dim>
class InjectionMonitor {
 public:
  // The case must have an injection.
  InjectionMonitor(const Case& c, const PointCloud<Dim>& cloud);

  // An injection point on a symmetry face feeds one wing of a fracture of twice the rate.
  bool one_wing() const { return one_wing_; }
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
  const Case& case_;
  bool one_wing_ = false;
  Index faces_[2] = {-1, -1};  // above and below the pre-crack at the injection point
  double normal_[2] = {0.0, 0.0};
};

}  // namespace muppm
