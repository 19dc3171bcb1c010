// What the case says a load is (docs/case-format.md `boundaries`, `loads`, `initial`,
// `fluid.injection`): the faces' entries, the regions' loads, initial values and the injection, as
// loads/ and the pore water take them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "muppm/discretization/geometry.hpp"
#include "muppm/loads/time_function.hpp"

namespace muppm {

enum class LoadKind { traction, displacement, velocity, body_force };

struct ComponentLoad {
  LoadKind kind;
  int component;  // 0..dim-1
  TimeFunctionPtr function;
};

struct BoundarySpec {
  Face face;
  std::string region;  // the part of the face the entry covers ("": all of it)
  std::vector<ComponentLoad> loads;
  TimeFunctionPtr pressure;  // prescribed pore pressure of the layer points (Pa), or null
  TimeFunctionPtr flux;      // water flux into the body through the face (m/s), or null
  bool symmetry = false;     // the layer mirrors the body: a plane of symmetry (§7)
  // How a prescribed pressure or displacement acts (formulation.md §7): true, the layer's values
  // are the body's reflected about the face (odd about the prescribed value, second order); false,
  // the value is prescribed on the layer's points (the boundary-layer method, first order).
  bool reflected = true;
  // With pore water: whether water crosses the face (false: the layer's pore water mirrors the
  // body's, no flow, and its layer carries no pore-pressure force), and whether the layer carries
  // no skeleton (a drained face free of load: the skeleton ends at the face).
  bool permeable = true;
  bool traction_free = false;
  // Whether the layer mirrors the body about the face moved by its prescribed normal
  // displacement (a reflected roller: only the normal component prescribed; formulation.md §7).
  bool reflects_displacement() const {
    return reflected && loads.size() == 1 && loads[0].kind == LoadKind::displacement && loads[0].component == face.axis;
  }
};

// A load on the body points of a region (docs/case-format.md, `loads`): prescribed displacement or
// velocity components, a body force (N/m^3), a prescribed pore pressure.
struct RegionLoadSpec {
  std::string region = "all";
  std::vector<ComponentLoad> loads;
  TimeFunctionPtr pressure;
};

struct InitialSpec {
  std::string region = "all";
  std::optional<Triple> displacement, velocity, micro_rotation, angular_velocity;
  std::optional<std::array<double, 9>> effective_stress;  // row-major 3x3
  bool effective_stress_balances_pressure = false;        // sigma_bar_0 = S_r(p0) p0 1: zero total stress
  std::optional<double> pressure, fracture_pressure;      // initial p and p_f (Pa)
};

// Water injected into the fracture spaces (hydraulic fracture): the rate (m^2/s per unit thickness
// in 2-D, m^3/s in 3-D; a function of time) shared by volume among the points that carry a fracture
// space at t = 0 within `radius` of `at` (docs/case-format.md).
struct InjectionSpec {
  Triple at{0, 0, 0};
  TimeFunctionPtr rate;
  double radius = 0.0;
};

}  // namespace muppm
