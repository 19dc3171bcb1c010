// What a run with an injection measures beside the budget (docs/kgd.md, docs/hydraulic-fracture.md):
// the wellbore width, in 3-D the crack radius, and the vertices of the case's rate (KGD in 2-D, the
// radial fracture in 3-D), for series.csv and run.log.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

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
  // The axes whose symmetry face passes through `at`: each halves the fracture the model holds (a
  // KGD wing at one face; an eighth of a penny crack at a corner of three).
  std::array<bool, 3> mirrored{false, false, false};
  std::optional<Precrack> crack;  // the first pre-crack: the wellbore width is measured across it
  KgdInput fracture;              // E, nu, mu, G_cr (the rate is the time function's)
};

template <int Dim>
class InjectionMonitor {
 public:
  InjectionMonitor(const InjectionSite& site, const PointCloud<Dim>& cloud);

  // How many copies of the modelled part make the whole fracture: 2 per symmetry face through the
  // injection point (a KGD wing: 2; an octant of a penny crack: 8).
  int copies() const;
  // The fracture of this injection: the case's skeleton, water and G_cr, copies() x the rate at t.
  KgdInput kgd_input(double t) const;
  // The vertices at t (kgd_toughness_vertex, kgd_viscosity_vertex), NaN before there is a rate.
  KgdFracture toughness_vertex(double t) const { return vertex(kgd_toughness_vertex, t); }
  KgdFracture viscosity_vertex(double t) const { return vertex(kgd_viscosity_vertex, t); }
  // The radial K vertex at t (3-D) and its dimensionless toughness K_m, NaN before there is a rate.
  RadialFracture radial_vertex(double t) const;
  double radial_toughness(double t) const;
  // The jump of the normal displacement between the body points nearest the injection point on
  // either side of the first pre-crack; where the crack plane is a symmetry face, twice the
  // normal displacement of the nearest point on the body's side (NaN without a pre-crack).
  double wellbore_width(const SolidState<Dim>& s) const;
  // 3-D: the radius of a disk of the fractured area of the first row of body points beside the
  // pre-crack's plane (each point its V^2/3), times its copies in the plane; NaN in 2-D.
  double crack_radius(const SolidState<Dim>& s) const;
  // run.log's line on the injection and the KGD regime at t = 0.
  std::string describe(std::size_t injection_points) const;

 private:
  KgdFracture vertex(KgdFracture (*solution)(const KgdInput&, double), double t) const;
  bool plane_mirrored() const;  // the pre-crack's plane is a symmetry face through the injection point
  InjectionSite site_;
  Index faces_[2] = {-1, -1};  // above and below the pre-crack at the injection point
  Vec<Dim> normal_ = Vec<Dim>::Zero();
  std::vector<Index> row_;        // 3-D: the first row of body points on the normal's side of the plane
  std::vector<double> row_area_;  // and the area each stands for
};

}  // namespace muppm
